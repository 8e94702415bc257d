// Argument parsing shared by this project's fixes: every error names the
// style, the keyword, the offending text or value and the accepted range.
#ifndef SOFTBOND_FIX_ARGS_H
#define SOFTBOND_FIX_ARGS_H

#include <cstdlib>
#include <sstream>
#include <string>

#include "error.h"

namespace softbond {

inline double parse_number(LAMMPS_NS::Error *error, const char *style, const char *keyword,
                           const char *text) {
  char *end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0') {
    std::ostringstream s;
    s << style << ": keyword '" << keyword << "' expects a number, got '" << text << "'";
    error->all(FLERR, s.str().c_str());
  }
  return v;
}

[[noreturn]] inline void out_of_range(LAMMPS_NS::Error *error, const char *style,
                                      const char *keyword, double v, const char *range) {
  std::ostringstream s;
  s << style << ": " << keyword << " = " << v << " is out of range; accepted range " << range;
  error->all(FLERR, s.str().c_str());
  std::abort();  // Error::all does not return
}

}  // namespace softbond

#endif
