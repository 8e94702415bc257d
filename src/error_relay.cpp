// See error_relay.h.
#include "error_relay.h"

#include <mpi.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "lammps.h"
#include "universe.h"

namespace softbond {
namespace {

struct Relay {
  LAMMPS_NS::LAMMPS *lmp;
  FILE *sink;  // the screen LIGGGHTS opened (nullptr: -screen none or rank > 0)
  std::string line;
  std::string previous;  // the last complete line that was not an error
};

// A script names what it is about to check by printing a line starting with
// "lab-check:" right before the command that may fail (LIGGGHTS 3.8's own
// message, e.g. "Substitution for illegal variable", names no variable).
std::string context(const Relay &r) {
  if (r.previous.compare(0, 10, "lab-check:") != 0) return "";
  return "  while " + r.previous;
}

void relay_line(Relay &r) {
  if (r.line.compare(0, 5, "ERROR") != 0) {
    if (r.line != "\n") r.previous = r.line;
    return;
  }
  std::fputs(r.line.c_str(), stderr);
  std::fputs(context(r).c_str(), stderr);
  std::fflush(stderr);
  // error->all writes to the log itself; error->one ("ERROR on proc") does not
  if (r.line.compare(0, 13, "ERROR on proc") == 0 && r.lmp->logfile) {
    std::fputs(r.line.c_str(), r.lmp->logfile);
    std::fflush(r.lmp->logfile);
  }
}

ssize_t relay_write(void *cookie, const char *buf, size_t n) {
  auto &r = *static_cast<Relay *>(cookie);
  if (r.sink) std::fwrite(buf, 1, n, r.sink);
  for (size_t i = 0; i < n; ++i) {
    r.line.push_back(buf[i]);
    if (buf[i] != '\n') continue;
    relay_line(r);
    r.line.clear();
  }
  return static_cast<ssize_t>(n);
}

int relay_close(void *cookie) {
  auto *r = static_cast<Relay *>(cookie);
  if (!r->line.empty()) relay_line(*r);
  const int status = r->sink ? std::fclose(r->sink) : 0;
  delete r;
  return status;
}

}  // namespace

void install_error_relay(LAMMPS_NS::LAMMPS *lmp) {
  if (lmp->screen == stdout) return;
  auto *relay = new Relay{lmp, lmp->screen, {}, {}};
  cookie_io_functions_t io{nullptr, relay_write, nullptr, relay_close};
  FILE *filtered = fopencookie(relay, "w", io);
  if (!filtered) {
    delete relay;
    return;
  }
  std::setvbuf(filtered, nullptr, _IOLBF, 4096);
  if (lmp->universe->uscreen == lmp->screen) lmp->universe->uscreen = filtered;
  lmp->screen = filtered;
}

}  // namespace softbond

// MPI profiling interface: LIGGGHTS's error paths end in MPI_Abort, which
// does not flush the C streams; flush them (screen filter, log) first.
extern "C" int MPI_Abort(MPI_Comm comm, int errorcode) {
  std::fflush(nullptr);
  return PMPI_Abort(comm, errorcode);
}
