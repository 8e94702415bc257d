#include "scene_runner.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace softbond_test {

std::string softbond_executable() { return SOFTBOND_EXECUTABLE; }

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

static std::string test_dir_name() {
  const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
  // Outside a test (a suite's set-up), the process ID: CTest runs the tests of a suite as
  // separate processes side by side, each with its own set-up.
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name()
                          : "suite-setup-" + std::to_string(getpid());
  for (char &c : name)
    if (c == '/') c = '_';
  return name;
}

static std::string quote(const std::string &s) { return "'" + s + "'"; }

static SceneRun run_in(const std::string &dir, const std::string &scene, const Vars &vars,
                       int nprocs, const std::string &executable);

SceneRun run_scene(const std::string &scene, const Vars &vars, int nprocs,
                   const std::string &executable) {
  static int counter = 0;
  const fs::path dir =
      fs::path(SOFTBOND_TEST_WORK_DIR) / (test_dir_name() + "-" + std::to_string(++counter));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto &entry : fs::directory_iterator(SOFTBOND_SCENE_DIR))
    fs::copy(entry.path(), dir / entry.path().filename(), fs::copy_options::recursive);
  return run_in(dir.string(), scene, vars, nprocs, executable);
}

SceneRun run_scene_in(const std::string &dir, const std::string &scene, const Vars &vars,
                      int nprocs) {
  return run_in(dir, scene, vars, nprocs, "");
}

static SceneRun run_in(const std::string &dir, const std::string &scene, const Vars &vars,
                       int nprocs, const std::string &executable) {
  SceneRun run;
  run.dir = dir;
  std::ostringstream cmd;
  cmd << "cd " << quote(run.dir) << " && ";
  if (nprocs > 1) cmd << "mpirun --allow-run-as-root --oversubscribe -np " << nprocs << " ";
  cmd << (executable.empty() ? softbond_executable() : executable) << " -in " << scene
      << " -log log.lammps";
  for (const auto &v : vars) cmd << " -var " << v.first << " " << quote(v.second);
  cmd << " > screen.txt 2>&1";
  const int status = std::system(cmd.str().c_str());
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.screen = read_text(run.file("screen.txt"));
  return run;
}

std::string sibling_dir(const SceneRun &from, const std::string &suffix) {
  const std::string dir = from.dir + suffix;
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto &e : fs::directory_iterator(from.dir))
    if (e.path().extension() == ".in" || e.path().filename() == "block.data")
      fs::copy(e.path(), dir + "/" + e.path().filename().string());
  return dir;
}

std::string read_text(const std::string &path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::vector<double>> read_table(const std::string &path) {
  std::vector<std::vector<double>> rows;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::vector<double> row;
    double v;
    while (s >> v) row.push_back(v);
    if (!row.empty() && s.eof()) rows.push_back(row);
  }
  return rows;
}

int CsvTable::col(const std::string &name) const {
  for (size_t c = 0; c < header.size(); ++c)
    if (header[c] == name) return static_cast<int>(c);
  return -1;
}

CsvTable read_csv(const std::string &path) {
  CsvTable t;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line) && !line.empty() && line[0] == '#') {
  }
  if (line.empty()) return t;
  std::istringstream h(line);
  std::string cell;
  while (std::getline(h, cell, ',')) t.header.push_back(cell);
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::vector<double> row;
    while (std::getline(s, cell, ',')) row.push_back(std::stod(cell));
    if (!row.empty()) t.rows.push_back(row);
  }
  return t;
}

std::vector<Crack> read_cracks(const std::string &path) {
  const CsvTable t = read_csv(path);
  std::vector<Crack> out;
  for (const auto &r : t.rows)
    out.emplace_back(long(r[t.col("step")]), int(r[t.col("id1")]), int(r[t.col("id2")]),
                     int(r[t.col("mode")]));
  return out;
}

double json_number(const std::string &text, const std::string &key) {
  std::smatch m;
  const std::regex re("\"" + key + "\"\\s*:\\s*([-+0-9.eE]+)");
  return std::regex_search(text, m, re) ? std::stod(m[1]) : NAN;
}

std::string json_string(const std::string &text, const std::string &key) {
  std::smatch m;
  const std::regex re("\"" + key + "\"\\s*:\\s*\"([^\"]*)\"");
  return std::regex_search(text, m, re) ? std::string(m[1]) : "";
}

std::vector<std::string> thermo_lines(const std::string &log_text) {
  std::vector<std::string> lines;
  std::istringstream s(log_text);
  std::string line;
  bool in_block = false;
  while (std::getline(s, line)) {
    if (line.find("Step") != std::string::npos && line.find("Atoms") != std::string::npos)
      in_block = true;
    if (line.rfind("Loop time", 0) == 0) in_block = false;
    if (in_block) lines.push_back(line);
  }
  return lines;
}

int count_lines_starting_with(const std::string &text, const std::string &prefix) {
  std::istringstream s(text);
  std::string line;
  int n = 0;
  while (std::getline(s, line))
    if (line.rfind(prefix, 0) == 0) ++n;
  return n;
}

std::string error_line(const std::string &screen) {
  std::istringstream s(screen);
  std::string line;
  while (std::getline(s, line))
    if (line.rfind("ERROR", 0) == 0) return line;
  return "";
}

}  // namespace softbond_test
