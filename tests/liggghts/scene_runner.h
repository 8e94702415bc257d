// Runs LIGGGHTS scenes with build/liggghts-softbond (or the packaged
// liggghts) in a fresh directory and reads their whitespace tables.
#ifndef SOFTBOND_TESTS_SCENE_RUNNER_H
#define SOFTBOND_TESTS_SCENE_RUNNER_H

#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace softbond_test {

using Vars = std::vector<std::pair<std::string, std::string>>;

struct SceneRun {
  int exit_code = -1;
  std::string dir;     // working directory of the run
  std::string screen;  // stdout + stderr
  std::string file(const std::string &name) const { return dir + "/" + name; }
};

// Copies tests/liggghts/scenes into a fresh directory named after the
// current test and runs `scene` there with -var NAME VALUE for each var.
SceneRun run_scene(const std::string &scene, const Vars &vars, int nprocs = 1,
                   const std::string &executable = "");

// Rows of numbers; lines starting with '#' or not numeric are skipped.
std::vector<std::vector<double>> read_table(const std::string &path);

std::string read_text(const std::string &path);

// A number or a string member of a flat JSON object (test.json, stop.json, summary.json):
// NaN or "" if absent or null.
double json_number(const std::string &text, const std::string &key);
std::string json_string(const std::string &text, const std::string &key);

// A CSV file with a header row (e.g. the crack table of fix softbond/cracks).
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  int col(const std::string &name) const;  // -1 if absent
};
CsvTable read_csv(const std::string &path);

// The rows of a crack table (fix softbond/cracks cracks.csv): step, id1, id2, mode.
using Crack = std::tuple<long, int, int, int>;
std::vector<Crack> read_cracks(const std::string &path);

// Runs a scene in an existing run directory (e.g. to continue from a restart).
SceneRun run_scene_in(const std::string &dir, const std::string &scene, const Vars &vars,
                      int nprocs = 1);

// A fresh directory named from's directory + suffix, holding from's scenes (*.in) and its
// block.data, for another run of the same block (e.g. on another MPI layout).
std::string sibling_dir(const SceneRun &from, const std::string &suffix);

// Thermo block lines (from the "Step" header to "Loop time") of a log.
std::vector<std::string> thermo_lines(const std::string &log_text);

std::string softbond_executable();

// A number as a -var value with all 17 significant digits.
std::string num(double v);

// Number of lines of text that start with prefix (e.g. "Loop time" of a log).
int count_lines_starting_with(const std::string &text, const std::string &prefix);

// The first line starting with "ERROR".
std::string error_line(const std::string &screen);

}  // namespace softbond_test

#endif
