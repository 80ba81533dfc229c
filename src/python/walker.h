#pragma once
// erl2d.WalkerEnv and erl2d.VectorWalkerEnv's native side: a body compiled with a config, one
// environment with Gymnasium's reset/step shape (and its frames for render_mode="rgb_array"),
// and n of them stepped in C++ threads in one call, each with exactly a single env's bits.
#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "cli/body_loading.h"

namespace erl2d::python {

// A body: the config (defaults, or a TOML file) and the compiled model, shared by every
// environment made from it (env::WalkerEnv keeps a reference to the model).
struct Body {
  std::string path;
  std::string config_path;
  std::unique_ptr<cli::LoadedBody> loaded;
  int obs_dim = 0, act_dim = 0;
};

std::shared_ptr<Body> load_body(const std::string& path, const std::string& config_path);

// Adds Body, load_body, _Env and _VectorEnv to erl2d._erl2d.
void add_walker(pybind11::module_& m);

}  // namespace erl2d::python
