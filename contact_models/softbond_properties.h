// LIGGGHTS glue shared by the pfc/linear and softbond models: connecting
// fix property/global values with range checks whose errors name the style,
// the property, the type pair, the offending value and the accepted range;
// and a guard that names the style when a pair_style keyword is unknown.
#ifndef SOFTBOND_PROPERTIES_H
#define SOFTBOND_PROPERTIES_H

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "atom.h"
#include "error.h"
#include "fix_property_global.h"
#include "global_properties.h"
#include "modify.h"
#include "property_registry.h"
#include "settings.h"
#include "softbond_private_access.h"

namespace softbond {
namespace glue {

// Accepted range of a property: lo < x (or lo <= x) and x <= hi.
struct Range {
  double lo;
  bool lo_inclusive;
  double hi;
  std::string text;  // e.g. "> 0", "[0, 1]"
};

inline Range positive() { return {0.0, false, HUGE_VAL, "> 0"}; }
inline Range non_negative() { return {0.0, true, HUGE_VAL, ">= 0"}; }
inline Range closed(double lo, double hi) {
  std::ostringstream s;
  s << "[" << lo << ", " << hi << "]";
  return {lo, true, hi, s.str()};
}

inline bool in_range(double x, const Range &r) {
  if (!std::isfinite(x)) return false;  // NaN or infinite
  return (r.lo_inclusive ? x >= r.lo : x > r.lo) && x <= r.hi;
}

inline void require_property_exists(LAMMPS_NS::LAMMPS *lmp, const char *name, const char *style,
                                    const char *unit, const Range &range) {
  const int n = lmp->atom->ntypes;
  LAMMPS_NS::Fix *fix = lmp->modify->find_fix_property(name, "property/global", "peratomtypepair",
                                                       n, n, style, false);
  if (fix) return;
  std::ostringstream s;
  s << style << ": required property '" << name << "' [" << unit
    << "] is missing; define it with 'fix ID all property/global " << name << " peratomtypepair "
    << n << " v11 v12 ...' (accepted range " << range.text << ")";
  lmp->error->all(FLERR, s.str().c_str());
}

inline void check_pair_values(LAMMPS_NS::LAMMPS *lmp, double **values, const char *name,
                              const char *style, const char *unit, const Range &range) {
  const int n = lmp->atom->ntypes;
  for (int a = 1; a <= n; ++a) {
    for (int b = 1; b <= n; ++b) {
      if (in_range(values[a][b], range)) continue;
      std::ostringstream s;
      s << style << ": " << name << "[" << a << "][" << b << "] = " << values[a][b] << " " << unit
        << (std::isfinite(values[a][b]) ? " is out of range" : " is not a finite number")
        << "; accepted range " << range.text;
      lmp->error->all(FLERR, s.str().c_str());
    }
  }
}

template <const char *Name>
MatrixProperty *create_pair_property(PropertyRegistry &registry, const char *caller, bool) {
  return MODEL_PARAMS::createPerTypePairProperty(registry, Name, caller);
}

// Connects a peratomtypepair property and checks every type pair against range.
template <const char *Name>
void connect_pair_property(PropertyRegistry &registry, double **&target, const char *style,
                           const char *unit, const Range &range) {
  LAMMPS_NS::LAMMPS *lmp = registry.getLAMMPS();
  require_property_exists(lmp, Name, style, unit, range);
  registry.registerProperty(Name, &create_pair_property<Name>);
  registry.connect(Name, target, style);
  check_pair_values(lmp, target, Name, style, unit, range);
}

// A setting that is reached only when no other setting took the keyword
// (Settings iterates its std::map by name and '~' sorts after all letters),
// so that the error names our style and lists the accepted keywords.
class UnknownKeywordGuard : public ::Setting {
 public:
  UnknownKeywordGuard(std::string style, const std::map<std::string, ::Setting *> *all)
      : ::Setting(kName, 0), style_(style), all_(all) {}
  int parseArguments(char **args) override {
    std::ostringstream s;
    s << "pair_style gran " << style_ << ": unknown keyword '" << args[0]
      << "' (or a keyword given in the wrong order); accepted keywords:";
    for (const auto &kv : *all_)
      if (kv.first != kName) s << " " << kv.first;
    error_message = s.str();
    return -1;
  }
  void print_value(FILE *) override {}
  static constexpr const char *kName = "~unknown-keyword-guard";

 private:
  std::string style_;
  const std::map<std::string, ::Setting *> *all_;
};

// A keyword with named choices, stored as the index of the choice; an unknown choice names
// the style, the keyword, the value and the accepted choices.
class ChoiceSetting : public ::Setting {
 public:
  ChoiceSetting(std::string style, std::string name, std::vector<std::string> choices, int &target)
      : ::Setting(name, 1), style_(style), choices_(choices), target_(&target) {}
  int parseArguments(char **args) override {
    if (name != args[0]) return 0;
    for (size_t c = 0; c < choices_.size(); ++c)
      if (choices_[c] == args[1]) {
        *target_ = static_cast<int>(c);
        return 2;
      }
    std::ostringstream s;
    s << style_ << ": " << name << " = '" << args[1] << "' is not accepted; accepted:";
    for (const auto &c : choices_) s << " " << c;
    error_message = s.str();
    return -1;
  }
  void print_value(FILE *out) override { fprintf(out, "%s", choices_[*target_].c_str()); }

 private:
  std::string style_;
  std::vector<std::string> choices_;
  int *target_;
};

// Registers a ChoiceSetting; target is set to default_index until the keyword is given.
inline void register_choice(::Settings &settings, const std::string &style, const std::string &name,
                            std::vector<std::string> choices, int &target, int default_index) {
  auto &map = access::settings_map(settings);
  target = default_index;
  if (map.count(name)) delete map[name];
  map[name] = new ChoiceSetting(style, name, choices, target);
}

// The last model to register names the style in the message.
inline void register_unknown_keyword_guard(::Settings &settings, const std::string &style) {
  auto &map = access::settings_map(settings);
  auto it = map.find(UnknownKeywordGuard::kName);
  if (it != map.end()) {
    delete it->second;
    map.erase(it);
  }
  map[UnknownKeywordGuard::kName] = new UnknownKeywordGuard(style, &map);
}

}  // namespace glue
}  // namespace softbond

#endif
