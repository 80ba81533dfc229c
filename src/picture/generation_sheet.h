#pragma once
// A generation of a trial folder on one page (erl2d render RUN --generation G, the served trial
// page): every individual's body at rest in a grid, one common scale, captioned with its id,
// fitness, segments and parent; the generation's best framed.
#include <cstddef>
#include <cstdint>
#include <string>

#include "runfolder/generation_row.h"

namespace erl2d::picture {

struct GenerationSheet {
  std::string svg;
  std::size_t bodies = 0;       // individuals drawn
  std::uint64_t best = 0;       // the generation's best individual (runfolder/best_of_generation.h)
  float best_fitness = 0;       // its fitness, m
};

// Generation g of the trial folder `trial_dir`, `columns` bodies per row. InputError naming the
// file for a missing generation, body or config.
GenerationSheet generation_sheet(const std::string& trial_dir, int g, int columns);

// One individual's body of the trial folder at rest, captioned `title` (its file is the row's
// morphology_file). InputError naming the file when it does not read.
std::string individual_body_svg(const std::string& trial_dir, const runfolder::GenerationRow& row,
                                const std::string& title);

}  // namespace erl2d::picture
