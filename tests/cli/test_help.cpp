// The command line's manners: bare `erl2d` lists the subcommands (exit 2), an unknown one is
// named with the closest match, usage errors carry the `erl2d: error:` prefix, every option's
// help shows its default and every subcommand's help ends with examples that parse; and every
// erl2d command the README shows still parses (ERL2D_CHECK_ARGS=1: parse, run nothing).
#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>
#include <sstream>

#include "support/files.h"
#include "support/run_cli.h"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using erl2d::test::run_cli;
using erl2d::test::run_cli_stderr;

namespace {

// The commands of `text` (one per line, after an optional "mpirun -n N " and the program path),
// as erl2d arguments.
std::vector<std::string> erl2d_commands(const std::string& text, const std::regex& line) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::smatch m;
  for (std::string l; std::getline(in, l);)
    if (std::regex_match(l, m, line)) {
      std::string args = m[1].str();
      if (const auto hash = args.find("   #"); hash != std::string::npos) args.resize(hash);  // a comment
      out.push_back(args);
    }
  return out;
}

}  // namespace

TEST_CASE("bare erl2d lists the subcommands and exits 2", "[cli][help]") {
  const auto r = run_cli_stderr("");
  CHECK(r.code == 2);
  CHECK_THAT(r.output, Contains("Subcommands:") && Contains("  run  ") && Contains("  resume  "));
  CHECK_THAT(r.output, Contains("erl2d: error: a subcommand is required"));
}

TEST_CASE("an unknown subcommand is named, with the closest one when it is close", "[cli][help]") {
  const auto far = run_cli_stderr("frobnicate --x");
  CHECK(far.code == 2);
  CHECK_THAT(far.output, StartsWith("erl2d: error: unknown subcommand 'frobnicate'; "));
  const auto near = run_cli_stderr("rn configs/smoke.toml");
  CHECK(near.code == 2);
  CHECK_THAT(near.output, StartsWith("erl2d: error: unknown subcommand 'rn' (did you mean 'run'?)"));
  CHECK_THAT(run_cli_stderr("reprot x").output, Contains("(did you mean 'report'?)"));
}

TEST_CASE("usage errors carry the erl2d: error: prefix and name the help command", "[cli][help]") {
  const auto missing = run_cli_stderr("run");
  CHECK(missing.code == 2);
  CHECK(missing.output == "erl2d: error: CONFIG: required, not given\nRun `erl2d run --help` for the options.\n");
  // CLI11's other messages in erl2d's form too: "WHAT: what is wrong".
  CHECK(run_cli_stderr("replay runs/x").output ==
        "erl2d: error: --generation: required, not given\nRun `erl2d replay --help` for the options.\n");
  CHECK(run_cli_stderr("report --trials").output ==
        "erl2d: error: --trials: needs a value\nRun `erl2d report --help` for the options.\n");
  const auto bad = run_cli_stderr("run configs/smoke.toml --threads 010");
  CHECK(bad.code == 2);
  CHECK_THAT(bad.output, StartsWith("erl2d: error: --threads: '010' is not a decimal integer"));
}

TEST_CASE("a mistyped option or config key is named with the one likely meant", "[cli][help]") {
  const auto flag = run_cli_stderr("run configs/smoke.toml --thread 2");
  CHECK(flag.code == 2);
  CHECK_THAT(flag.output, Contains("erl2d: error: unknown option --thread (did you mean --threads?)"));
  const auto with_value = run_cli_stderr("run configs/smoke.toml --thrads=2");
  CHECK_THAT(with_value.output, Contains("unknown option --thrads (did you mean --threads?)"));
  const auto far = run_cli_stderr("run configs/smoke.toml --zzzzzz");
  CHECK_THAT(far.output, Contains("unknown option --zzzzzz") && !Contains("did you mean"));
  const auto key = run_cli_stderr("run configs/smoke.toml --set ppo.learning_rat=0.001");
  CHECK(key.code == 2);
  CHECK_THAT(key.output, Contains("unknown config key ppo.learning_rat (did you mean ppo.learning_rate?)"));
}

TEST_CASE("a config copied elsewhere names the key, the path and the folder it was resolved against", "[cli][config]") {
  const auto dir = erl2d::test::fresh_dir("copied_config");
  erl2d::test::spit(dir / "smoke.toml", erl2d::test::slurp(ERL2D_SOURCE_DIR "/configs/smoke.toml"));
  const auto r = run_cli_stderr("run " + (dir / "smoke.toml").string() + " --out " + (dir / "out").string());
  CHECK(r.code == 2);
  CHECK_THAT(r.output, Contains((dir / "smoke.toml").string() + ": experiment.seeds = \"../seeds/thesis.txt\": no such "
                                "seed list") &&
                           Contains("resolved against the config file's folder, " + dir.string()));
  CHECK_FALSE(std::filesystem::exists(dir / "out"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("every subcommand's help shows option defaults and ends with examples that parse", "[cli][help]") {
  // The subcommands, from the table `erl2d --help` prints.
  const std::string top = run_cli("--help").output;
  std::vector<std::string> names;
  {
    std::istringstream in(top.substr(top.find("Subcommands:\n")));
    std::smatch m;
    const std::regex row(R"(  ([a-z]+) {2,}.*)");
    for (std::string l; std::getline(in, l);)
      if (std::regex_match(l, m, row)) names.push_back(m[1].str());
  }
  CHECK(names.size() >= 14);
  for (const std::string& name : names) {
    INFO(name);
    const auto help = run_cli(name + " --help");
    REQUIRE(help.code == 0);
    const auto examples = help.output.find("\nExamples:\n  erl2d ");
    REQUIRE(examples != std::string::npos);
    const auto commands = erl2d_commands(help.output.substr(examples),
                                         std::regex(R"(  (?:mpirun -n \d+ )?erl2d (.*))"));
    REQUIRE(!commands.empty());
    for (const std::string& args : commands) {
      INFO(args);
      const auto parsed = run_cli(args, "ERL2D_CHECK_ARGS=1");
      INFO(parsed.output);
      CHECK(parsed.code == 0);
      CHECK(args.rfind(name, 0) == 0);
    }
  }
  CHECK_THAT(run_cli("run --help").output, Contains("--threads INT=1 ") && Contains("--trials TEXT=0 "));
  CHECK_THAT(run_cli("simulate --help").output, Contains("--seed INT=1 "));
}

TEST_CASE("every erl2d command the README and docs/ show parses", "[cli][help][docs]") {
  std::vector<std::string> pages = {"README.md"};
  for (const auto& e : std::filesystem::recursive_directory_iterator(ERL2D_SOURCE_DIR "/docs"))
    if (e.path().extension() == ".md") pages.push_back(std::filesystem::relative(e.path(), ERL2D_SOURCE_DIR).string());
  std::size_t total = 0;
  for (const std::string& page : pages) {
    const std::string text = erl2d::test::slurp(std::string(ERL2D_SOURCE_DIR "/") + page);
    const auto commands =
        erl2d_commands(text, std::regex(R"(    (?:mpirun -n \d+ )?(?:build/src/cli/)?erl2d (.*))"));
    total += commands.size();
    for (const std::string& args : commands) {
      INFO(page << ": erl2d " << args);
      const auto parsed = run_cli(args, "ERL2D_CHECK_ARGS=1");
      INFO(parsed.output);
      CHECK(parsed.code == 0);
    }
  }
  CHECK(total >= 12);
}

TEST_CASE("the README's two commands exist and take no arguments", "[cli][help][docs]") {
  const std::string readme = erl2d::test::slurp(ERL2D_SOURCE_DIR "/README.md");
  for (const std::string tool : {"tools/run-demo", "tools/run-tests"}) {
    INFO(tool);
    CHECK(readme.find("\n    " + tool + "\n") != std::string::npos);  // alone on its line, as shown
    const std::filesystem::path file = std::filesystem::path(ERL2D_SOURCE_DIR) / tool;
    REQUIRE(std::filesystem::is_regular_file(file));
    CHECK((std::filesystem::status(file).permissions() & std::filesystem::perms::owner_exec) != std::filesystem::perms::none);
  }
  // Its first page: the command, the result and the picture within the first 40 lines, and short.
  std::istringstream in(readme);
  std::string head, line;
  int lines = 0;
  while (std::getline(in, line))
    if (++lines <= 40) head += line + "\n";
  CHECK(lines < 160);
  CHECK(head.find("    tools/run-demo\n") != std::string::npos);
  CHECK(head.find("    tools/run-tests\n") != std::string::npos);
  CHECK(head.find("![") != std::string::npos);
  CHECK(head.find("Felag") != std::string::npos);
}
