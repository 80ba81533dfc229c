// erl2d run/resume --mpi under a real mpirun (OpenMPI, --oversubscribe: more ranks than cores):
// the same bits as a thread run for 3 ranks and for 2 ranks with 2 threads; a worker rank that
// is killed or hangs ends the job with rank 0's snapshot written and exit 1 naming the rank,
// and resume (with or without MPI) continues exactly; SIGUSR1 through mpirun stops with 75.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <unistd.h>

#include "support/files.h"
#include "support/run_cli.h"
#include "support/same_trials.h"
#include "support/skip.h"

using Catch::Matchers::Contains;
using erl2d::test::fresh_dir;
using erl2d::test::require_same_trials;
using erl2d::test::run_cli;
using erl2d::test::run_shell;
using erl2d::test::slurp;
namespace fs = std::filesystem;

namespace {

// mpirun with the environment the suite needs: root allowed (CI containers run as root), and
// under AddressSanitizer no leak check at exit: OpenMPI's components (dlopened, unloaded at
// MPI_Finalize) keep thousands of allocations that LeakSanitizer can no longer attribute to a
// library, so no suppression list can name them. Memory errors are still checked; erl2d's own
// MPI message code is leak-checked in-process (test_message.cpp).
std::string no_leak_check() {
  return erl2d::test::kAddressSanitizer ? "ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:strict_string_checks=1 " : "";
}
std::string mpirun() {
  return no_leak_check() +
         "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1 mpirun "
         "--oversubscribe";
}

bool have_mpirun() { return run_shell("command -v mpirun >/dev/null 2>&1").code == 0; }

// A smoke run long enough (about 2 s on one core) for a rank to be stopped in the middle.
const std::string kLonger = " --set experiment.generations=8 --set env.episode_steps=1500";


// Runs `mpirun -n 3 erl2d run ... --mpi` in the background, waits for trial 0's first snapshot,
// then does `action` to the rank of this job whose OMPI_COMM_WORLD_RANK is `rank` (or to mpirun
// for -1); `env` goes before mpirun. The output ends with "mpirun=RC".
erl2d::test::CliResult run_and_signal(const fs::path& out, const std::string& extra, int rank,
                                      const std::string& action, const std::string& env = "") {
  const fs::path first = out / "trial_00" / "snapshot.bin";
  const std::string target =
      rank < 0 ? "p=$pid"
               : "p=; for c in $(pgrep -f -- '--out " + out.string() + "'); do tr '\\0' '\\n' < /proc/$c/environ "
                 "2>/dev/null | grep -qx OMPI_COMM_WORLD_RANK=" + std::to_string(rank) + " && p=$c; done";
  const std::string script = env + " " + mpirun() + " -n 3 " ERL2D_CLI " run configs/smoke.toml --trials 0-1" + kLonger +
                             " --mpi --out " + out.string() + extra + " 2>&1 & pid=$!; i=0; while [ ! -f " +
                             first.string() + " ] && [ $i -lt 6000 ]; do sleep 0.01; i=$((i+1)); done; " + target +
                             "; echo signalled=$p; " + action + " $p; wait $pid; echo mpirun=$?";
  return run_shell("cd '" ERL2D_SOURCE_DIR "' && (" + script + ")");
}

}  // namespace

TEST_CASE("run --mpi on 3 ranks and on 2 ranks x 2 threads gives the thread run's bits and the smoke golden",
          "[mpi][cli][determinism]") {
  if (!have_mpirun()) ERL2D_SKIP("mpirun not installed (tools/install-deps installs openmpi-bin)");
  const fs::path threads = fresh_dir("mpi_threads"), three = fresh_dir("mpi_three"), two = fresh_dir("mpi_two");
  REQUIRE(run_cli("run configs/smoke.toml --trials 0-1 --out " + threads.string()).code == 0);
  const auto a = run_cli("run configs/smoke.toml --trials 0-1 --mpi --out " + three.string(), mpirun() + " -n 3");
  INFO(a.output);
  REQUIRE(a.code == 0);
  CHECK_THAT(a.output, Contains("2 MPI worker rank(s) with 2 thread(s) in all"));
  const auto b =
      run_cli("run configs/smoke.toml --trials 0-1 --mpi --threads 2 --out " + two.string(), mpirun() + " -n 2");
  INFO(b.output);
  REQUIRE(b.code == 0);
  CHECK_THAT(b.output, Contains("1 MPI worker rank(s) with 2 thread(s) in all"));
  for (const fs::path& run : {three, two}) {
    const auto v = run_cli("verify " + (run / "trial_00").string() + " --golden golden/trial-smoke-erl.csv");
    INFO(v.output);
    CHECK(v.code == 0);
    CHECK(require_same_trials(threads, run, 2) > 20);
  }
  for (const fs::path& d : {threads, three, two}) fs::remove_all(d);
}

TEST_CASE("run --mpi with two controllers per body gives the thread run's bits and its golden",
          "[mpi][cli][determinism][controllers][whole-run]") {
  if (!have_mpirun()) ERL2D_SKIP("mpirun not installed (tools/install-deps installs openmpi-bin)");
  const fs::path threads = fresh_dir("mpi_controllers_threads"), ranks = fresh_dir("mpi_controllers_ranks");
  REQUIRE(run_cli("run configs/smoke-controllers.toml --trials 0-1 --threads 2 --out " + threads.string()).code == 0);
  const auto a = run_cli("run configs/smoke-controllers.toml --trials 0-1 --mpi --out " + ranks.string(),
                         mpirun() + " -n 3");
  INFO(a.output);
  REQUIRE(a.code == 0);
  const auto v = run_cli("verify " + ranks.string() + " --golden golden/trial-smoke-controllers.csv");
  INFO(v.output);
  CHECK(v.code == 0);
  CHECK(require_same_trials(threads, ranks, 2) > 20);
  for (const fs::path& d : {threads, ranks}) fs::remove_all(d);
}

TEST_CASE("run --mpi with learner parts (OpenAI-ES, design learning, Lamarckian) gives its golden",
          "[mpi][cli][determinism][es][design][whole-run]") {
  if (!have_mpirun()) ERL2D_SKIP("mpirun not installed (tools/install-deps installs openmpi-bin)");
  // ES's and the design's state travel between ranks as learner parts (task codec version 3).
  for (const char* name : {"smoke-es", "smoke-design", "smoke-lamarckian"}) {
    INFO(name);
    const fs::path ranks = fresh_dir(std::string("mpi_parts_") + name);
    const auto a = run_cli(std::string("run configs/") + name + ".toml --trials 0-1 --mpi --out " + ranks.string(),
                           mpirun() + " -n 3");
    INFO(a.output);
    REQUIRE(a.code == 0);
    const auto v = run_cli("verify " + ranks.string() + " --golden golden/trial-" + name + ".csv");
    INFO(v.output);
    CHECK(v.code == 0);
    fs::remove_all(ranks);
  }
}

TEST_CASE("a killed worker rank ends the MPI job naming it with the snapshot written and resume continues exactly",
          "[mpi][cli][faults][determinism][slow]") {
  if (!have_mpirun()) ERL2D_SKIP("mpirun not installed (tools/install-deps installs openmpi-bin)");
  const fs::path straight = fresh_dir("mpi_kill_straight"), killed = fresh_dir("mpi_kill");
  REQUIRE(run_cli("run configs/smoke.toml --trials 0-1 --threads 2" + kLonger + " --out " + straight.string()).code ==
          0);
  // OpenMPI's mpirun would end the whole job itself within a second of a rank's death; with
  // orte_abort_on_non_zero_status=0 it leaves that to rank 0, which notices the silence.
  const auto r = run_and_signal(killed, " --mpi-timeout 2", 2, "kill -KILL", "OMPI_MCA_orte_abort_on_non_zero_status=0");
  INFO(r.output);
  REQUIRE_THAT(r.output, Contains("signalled=") && !Contains("signalled=\n"));
  CHECK_THAT(r.output, Contains("erl2d: error: the MPI job lost a rank: rank 2 sent nothing for 2 s"));
  CHECK_THAT(r.output, Contains("continue the whole run with:\n  mpirun -n 3 erl2d resume " + killed.string() +
                                " --mpi\n"));
  // Rank 0 ends the job with MPI_Abort. OpenMPI announces that through its show_help channel,
  // which now and then fails while the job is torn down ("ORTE_ERROR_LOG: Out of resource in file
  // .../show_help.c", seen in a clean-clone CI run); the abort itself happened (mpirun exits 1).
  const bool abort_announced =
      r.output.find("MPI_ABORT was invoked on rank 0 in communicator MPI_COMM_WORLD\nwith errorcode 1.") !=
          std::string::npos ||
      r.output.find("show_help.c") != std::string::npos;
  CHECK(abort_announced);
  CHECK(r.output.find("mpirun=0") == std::string::npos);
  CHECK(fs::exists(killed / "trial_00" / "snapshot.bin"));
  // Resumed without MPI: the snapshot does not care where it was written.
  const auto resumed = run_cli("resume " + killed.string() + " --threads 2");
  INFO(resumed.output);
  REQUIRE(resumed.code == 0);
  CHECK(require_same_trials(straight, killed, 2) > 40);
  fs::remove_all(straight);
  fs::remove_all(killed);
}

TEST_CASE("a hung worker rank ends the MPI job with exit 1, resume --mpi continues exactly, SIGUSR1 stops with 75",
          "[mpi][cli][faults][stops][determinism][slow]") {
  if (!have_mpirun()) ERL2D_SKIP("mpirun not installed (tools/install-deps installs openmpi-bin)");
  const fs::path straight = fresh_dir("mpi_hang_straight"), hung = fresh_dir("mpi_hang"), stopped = fresh_dir("mpi_usr1");
  REQUIRE(run_cli("run configs/smoke.toml --trials 0-1 --threads 2" + kLonger + " --out " + straight.string()).code ==
          0);
  const auto h = run_and_signal(hung, " --mpi-timeout 2", 1, "kill -STOP");
  INFO(h.output);
  CHECK_THAT(h.output, Contains("the MPI job lost a rank: rank 1 sent nothing for 2 s (--mpi-timeout): it died or hangs"));
  CHECK_THAT(h.output, Contains("mpirun=1"));
  const auto hr = run_cli("resume " + hung.string() + " --mpi --threads 2", mpirun() + " -n 2");
  INFO(hr.output);
  REQUIRE(hr.code == 0);
  CHECK(require_same_trials(straight, hung, 2) > 40);

  // What a Slurm batch script forwards: SIGUSR1 to mpirun, which passes it on to every rank.
  const auto s = run_and_signal(stopped, "", -1, "kill -USR1");
  INFO(s.output);
  CHECK_THAT(s.output, Contains("erl2d: stopped: "));
  CHECK_THAT(s.output, Contains("mpirun -n 3 erl2d resume " + stopped.string() + " --mpi\n"));
  CHECK_THAT(s.output, Contains("mpirun=75"));
  const auto sr = run_cli("resume " + stopped.string() + " --mpi", mpirun() + " -n 3");
  INFO(sr.output);
  REQUIRE(sr.code == 0);
  CHECK(require_same_trials(straight, stopped, 2) > 40);
  for (const fs::path& d : {straight, hung, stopped}) fs::remove_all(d);
}

TEST_CASE("erl2d run --mpi outside an MPI job is a usage error, exit 2", "[mpi][cli][errors]") {
  // A singleton MPI job (MPI_Init without mpirun) that erl2d ends at once.
  const auto r = run_cli("run configs/smoke.toml --mpi --out " + fresh_dir("mpi_alone").string(), no_leak_check());
  CHECK(r.code == 2);
  CHECK_THAT(r.output, Contains("--mpi: ") && Contains("mpirun -n N erl2d ... --mpi"));
}

TEST_CASE("erl2d bench mpi times 1..N-1 worker ranks against rank 0's threads with the same results",
          "[mpi][cli][bench]") {
  if (!have_mpirun()) ERL2D_SKIP("mpirun not installed (tools/install-deps installs openmpi-bin)");
  const auto r = run_cli("bench mpi --steps 200 --tasks 4", mpirun() + " -n 3");
  INFO(r.output);
  CHECK(r.code == 0);
  CHECK_THAT(r.output, Contains("rank0_threads_tasks_per_s") && Contains("workers_2_scaling"));
  CHECK_THAT(r.output, Contains("results_identical                     yes"));
  // --json: a count is a JSON integer ("tasks": 4, not 4.0), a rate keeps its decimals.
  const auto j = run_cli("bench mpi --steps 200 --tasks 4 --json", mpirun() + " -n 2");
  INFO(j.output);
  CHECK(j.code == 0);
  CHECK(erl2d::test::json_field(j.output, "tasks") == "4");
  CHECK(erl2d::test::json_field(j.output, "episode_steps") == "200");
  CHECK(erl2d::test::json_field(j.output, "threads_per_rank") == "1");
}
