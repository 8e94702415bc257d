#include "fix_softbond_cracks.h"

#include <mpi.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "comm.h"
#include "fix_softbond_bonds.h"
#include "modify.h"
#include "error.h"
#include "fix_args.h"
#include "output.h"
#include "softbond_crack_schema.h"
#include "update.h"

namespace softbond {

// A ParaView collection (.pvd) listing the files of a time series.
class PvdSeries {
 public:
  explicit PvdSeries(std::string prefix) : prefix_(std::move(prefix)) {}
  std::string add(int64_t step, double time_s) {
    std::ostringstream name;
    name << prefix_ << "_" << step << ".vtp";
    entries_.push_back({time_s, name.str()});
    write();
    return name.str();
  }
  // An empty collection (probes that the prefix can be written).
  bool write_empty() const { return write(); }

 private:
  bool write() const {
    std::ofstream out(prefix_ + ".pvd");
    if (!out) return false;
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
        << "  <Collection>\n";
    out.precision(17);
    for (const auto &e : entries_) {
      const std::string base = e.second.substr(e.second.find_last_of('/') + 1);
      out << "    <DataSet timestep=\"" << e.first << "\" part=\"0\" file=\"" << base << "\"/>\n";
    }
    out << "  </Collection>\n</VTKFile>\n";
    return bool(out);
  }
  std::string prefix_;
  std::vector<std::pair<double, std::string>> entries_;
};

namespace {

constexpr const char *kStyle = "fix softbond/cracks";
// A BreakEvent travels between ranks and into restart files as its bytes, in doubles.
constexpr int kPacked = (sizeof(BreakEvent) + sizeof(double) - 1) / sizeof(double);
constexpr int kRestartHead = 7;  // doubles before the events in the restart record

void pack(const BreakEvent &e, double *b) {
  b[kPacked - 1] = 0.0;
  std::memcpy(b, &e, sizeof(BreakEvent));
}

BreakEvent unpack(const double *b) {
  static_assert(std::is_trivially_copyable<BreakEvent>::value, "BreakEvent travels as bytes");
  BreakEvent e;
  std::memcpy(static_cast<void *>(&e), b, sizeof(BreakEvent));
  return e;
}

// Gathers equal-sized records of n doubles from all ranks onto rank 0.
std::vector<double> gather_to_root(MPI_Comm world, const std::vector<double> &local) {
  int me, nprocs;
  MPI_Comm_rank(world, &me);
  MPI_Comm_size(world, &nprocs);
  int count = static_cast<int>(local.size());
  std::vector<int> counts(nprocs), displs(nprocs);
  MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, world);
  int total = 0;
  for (int r = 0; r < nprocs; ++r) {
    displs[r] = total;
    total += counts[r];
  }
  std::vector<double> all(me == 0 ? total : 0);
  MPI_Gatherv(local.data(), count, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE,
              0, world);
  return all;
}

bool event_order(const BreakEvent &a, const BreakEvent &b) {
  if (a.step != b.step) return a.step < b.step;
  if (a.id1 != b.id1) return a.id1 < b.id1;
  return a.id2 < b.id2;
}

// The CSV header and rows, from the crack schema (softbond_crack_schema.h).
std::string csv_header() {
  std::string h;
  for (const CrackColumn &c : kCrackColumns) h += std::string(h.empty() ? "" : ",") + c.name;
  return h + "\n";
}

std::string csv_row(const BreakEvent &e) {
  std::string row;
  char buf[64];
  for (const CrackColumn &c : kCrackColumns) {
    const double v = c.value(e);
    if (c.kind == kInteger)
      snprintf(buf, sizeof(buf), "%lld", static_cast<long long>(v));
    else
      snprintf(buf, sizeof(buf), "%.12g", v);
    row += (row.empty() ? "" : ",") + std::string(buf);
  }
  return row + "\n";
}

// The point array of columns first .. end - 1 of the schema over the cracks.
vtkSmartPointer<vtkDataArray> crack_array(const std::vector<BreakEvent> &cracks, size_t first,
                                          size_t end) {
  vtkSmartPointer<vtkDataArray> a;
  if (kCrackColumns[first].kind == kInteger)
    a = vtkSmartPointer<vtkIntArray>::New();
  else
    a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(kCrackColumns[first].vtk);
  a->SetNumberOfComponents(static_cast<int>(end - first));
  std::vector<double> tuple(end - first);
  for (const BreakEvent &e : cracks) {
    for (size_t k = first; k < end; ++k) tuple[k - first] = kCrackColumns[k].value(e);
    a->InsertNextTuple(tuple.data());
  }
  return a;
}

}  // namespace

FixSoftbondCracks::FixSoftbondCracks(LAMMPS_NS::LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg) {
  vector_flag = 1;
  size_vector = 7;
  global_freq = 1;
  extvector = 0;
  restart_global = 1;
  for (int f = 0; f < modify->nfix; ++f)
    if (modify->fix[f] && modify->fix[f] != this &&
        strcmp(modify->fix[f]->style, "softbond/cracks") == 0)
      error->all(FLERR,
                 "fix softbond/cracks: only one such fix may be defined (found another: "
                 "'unfix' it first)");
  parse(narg, arg);
  open_outputs();
}

// Opens the table and probes the VTK prefixes on rank 0; every rank stops
// with the same error if one cannot be written.
void FixSoftbondCracks::open_outputs() {
  std::string failed, reason;
  if (comm->me == 0) {
    if (!csv_path_.empty()) {
      std::ifstream probe(csv_path_);
      const bool has_content = append_ && probe.good() && probe.peek() != EOF;
      csv_ = fopen(csv_path_.c_str(), append_ ? "a" : "w");
      if (!csv_)
        failed = "file '" + csv_path_ + "'", reason = std::strerror(errno);
      else if (!has_content)
        fputs(csv_header().c_str(), csv_), fflush(csv_);
    }
    for (const std::string *prefix : {&vtk_prefix_, &bond_prefix_}) {
      if (prefix->empty() || !failed.empty()) continue;
      if (!PvdSeries(*prefix).write_empty())
        failed = "'" + *prefix + ".pvd' (vtk/bonds prefix)", reason = std::strerror(errno);
    }
  }
  int bad = failed.empty() ? 0 : 1;
  MPI_Bcast(&bad, 1, MPI_INT, 0, world);
  if (bad) {
    const std::string msg = std::string(kStyle) + ": cannot open " + failed + " for writing (" +
                            reason + "; does the directory exist and is it writable?)";
    error->all(FLERR, msg.c_str());
  }
  if (!vtk_prefix_.empty()) crack_series_ = new PvdSeries(vtk_prefix_);
  if (!bond_prefix_.empty()) bond_series_ = new PvdSeries(bond_prefix_);
}

FixSoftbondCracks::~FixSoftbondCracks() {
  if (csv_) fclose(csv_);
  delete crack_series_;
  delete bond_series_;
}

void FixSoftbondCracks::parse(int narg, char **arg) {
  auto every = [&](const char *key, const char *text) {
    char *end = nullptr;
    const long n = std::strtol(text, &end, 10);
    if (end == text || *end != '\0' || n < 1) {
      std::ostringstream s;
      s << kStyle << ": " << key << " interval = '" << text << "' is out of range; accepted >= 1";
      error->all(FLERR, s.str().c_str());
    }
    return static_cast<int>(n);
  };
  for (int a = 3; a < narg;) {
    const std::string key = arg[a];
    if (key == "file") {
      require_values(error, kStyle, a, 1, narg, arg);
      csv_path_ = arg[a + 1];
      a += 2;
    } else if (key == "append") {
      require_values(error, kStyle, a, 1, narg, arg);
      const std::string v = arg[a + 1];
      if (v != "yes" && v != "no") {
        std::ostringstream s;
        s << kStyle << ": append = '" << v << "' is not accepted; accepted values: yes no";
        error->all(FLERR, s.str().c_str());
      }
      append_ = v == "yes";
      a += 2;
    } else if (key == "vtk" || key == "bonds") {
      require_values(error, kStyle, a, 2, narg, arg);
      (key == "vtk" ? vtk_prefix_ : bond_prefix_) = arg[a + 1];
      (key == "vtk" ? vtk_every_ : bond_every_) = every(key.c_str(), arg[a + 2]);
      a += 3;
    } else {
      std::ostringstream s;
      s << kStyle << ": unknown keyword '" << key << "'; accepted keywords: file append vtk bonds";
      error->all(FLERR, s.str().c_str());
    }
  }
}

int FixSoftbondCracks::setmask() { return LAMMPS_NS::FixConst::END_OF_STEP; }

// The bond store records breaks while a fix of this style exists (FixSoftbondBonds::init).
void FixSoftbondCracks::init() { store_ = FixSoftbondBonds::require(lmp, kStyle); }

double FixSoftbondCracks::sim_time_s() const { return update->get_cur_time() + time_offset_s_; }

void FixSoftbondCracks::setup(int) {
  if (restart_step_ >= 0) {
    const double lost = update->atime + (restart_step_ - update->atimestep) * update->dt;
    time_offset_s_ = restart_time_s_ - lost;
    restart_step_ = -1;
  }
  collect();
  if (bond_series_ && output_step(bond_every_)) write_bond_vtk();
}

bool FixSoftbondCracks::output_step(int every) const {
  return every > 0 && update->ntimestep % every == 0;
}

// Events are gathered only at steps that already pay for output (thermo,
// VTK), at restart writes, when a value of the fix is asked for, and at the
// end of a run: a step without output costs no MPI collective.
void FixSoftbondCracks::end_of_step() {
  if (!store_)
    error->all(FLERR,
               "fix softbond/cracks: the fix was never set up: the first run after defining it "
               "was 'run N pre no'; use run N (pre yes)");
  const bool vtk = crack_series_ && output_step(vtk_every_);
  if (vtk || update->ntimestep == output->next_thermo) collect();
  if (vtk) write_crack_vtk();
  if (bond_series_ && output_step(bond_every_)) write_bond_vtk();
}

void FixSoftbondCracks::post_run() { collect(); }

// Moves the break events of all ranks to rank 0, in (step, id1, id2) order,
// so the table does not depend on the MPI layout.  One MPI_Allreduce of the
// pending counts (and of the bond census); the gather only if a bond broke.
void FixSoftbondCracks::collect() {
  if (!store_) store_ = FixSoftbondBonds::require(lmp, kStyle);  // a value read before a run
  const std::vector<BreakEvent> breaks = store_->take_breaks();
  const std::pair<int64_t, int64_t> census = store_->census();
  double local[4] = {double(breaks.size()), 0, 0, 0};
  for (const BreakEvent &e : breaks) {
    local[e.mode == kCrackTensile ? 1 : 2] += 1.0;
    local[3] += e.info.both_criteria ? 1.0 : 0.0;
  }
  double global[4];
  MPI_Allreduce(local, global, 4, MPI_DOUBLE, MPI_SUM, world);
  n_tensile_ += global[1];
  n_shear_ += global[2];
  n_ties_ += global[3];
  bonds_intact_ = double(census.first);
  bonds_softening_ = double(census.second);
  if (global[0] == 0.0) return;
  std::vector<double> packed(breaks.size() * kPacked);
  for (size_t e = 0; e < breaks.size(); ++e) pack(breaks[e], &packed[e * kPacked]);
  const std::vector<double> all = gather_to_root(world, packed);
  if (comm->me != 0) return;
  std::vector<BreakEvent> events;
  for (size_t k = 0; k < all.size(); k += kPacked) {
    events.push_back(unpack(&all[k]));
    events.back().time_s += time_offset_s_;
    events.back().phase = phase_;
  }
  std::sort(events.begin(), events.end(), event_order);
  write_csv(events);
  all_.insert(all_.end(), events.begin(), events.end());
}

// One write per batch of whole rows, then a flush: a killed run leaves at
// most an unterminated last line (doc/fix_softbond_cracks.md).
void FixSoftbondCracks::write_csv(const std::vector<BreakEvent> &events) {
  if (!csv_) return;
  std::string rows;
  for (const auto &e : events) rows += csv_row(e);
  fwrite(rows.data(), 1, rows.size(), csv_);
  fflush(csv_);
}

// One point per crack at x_c, with the schema's VTK arrays (columns of one array name are its
// components; integer columns are Int32 arrays).
void FixSoftbondCracks::write_crack_polydata(const std::string &path,
                                             LAMMPS_NS::bigint last_step) const {
  std::vector<BreakEvent> cracks;
  for (const auto &e : all_)
    if (e.step <= last_step) cracks.push_back(e);
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  for (const auto &e : cracks) {
    const vtkIdType id = points->InsertNextPoint(e.position_m);
    verts->InsertNextCell(1, &id);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetVerts(verts);
  for (size_t c = 0; c < kCrackColumns.size();) {
    const std::string name = kCrackColumns[c].vtk;
    size_t end = c + 1;
    while (end < kCrackColumns.size() && name == kCrackColumns[end].vtk) ++end;
    if (!name.empty()) poly->GetPointData()->AddArray(crack_array(cracks, c, end));
    c = end;
  }
  auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  writer->SetFileName(path.c_str());
  writer->SetInputData(poly);
  writer->Write();
}

void FixSoftbondCracks::write_crack_vtk() {
  if (comm->me != 0) return;
  last_series_step_ = update->ntimestep;
  write_crack_polydata(crack_series_->add(update->ntimestep, sim_time_s()), update->ntimestep);
}

void FixSoftbondCracks::write_frame(const std::string &path, LAMMPS_NS::bigint last_step) {
  collect();
  if (comm->me == 0) write_crack_polydata(path, last_step);
}

long FixSoftbondCracks::loading_cracks_where(const std::function<bool(const double *)> &inside) {
  collect();
  long n = 0;
  if (comm->me == 0)
    n = long(std::count_if(all_.begin(), all_.end(), [&](const BreakEvent &e) {
      return e.phase == kPhaseLoading && inside(e.position_m);
    }));
  MPI_Bcast(&n, 1, MPI_LONG, 0, world);
  return n;
}

void FixSoftbondCracks::start_loading() {
  collect();
  phase_ = kPhaseLoading;
}

int FixSoftbondCracks::modify_param(int narg, char **arg) {
  if (narg < 1 || strcmp(arg[0], "vtk") != 0) return 0;
  if (narg < 3)
    error->all(FLERR, "fix_modify (fix softbond/cracks): keyword 'vtk' needs 2 value(s)");
  if (crack_series_)
    error->all(FLERR,
               "fix_modify (fix softbond/cracks): vtk = a second crack series; accepted: one vtk "
               "series per fix (keyword vtk of the fix or one fix_modify)");
  char *words[6] = {arg[0], arg[0], arg[0], arg[0], arg[1], arg[2]};
  parse(6, words);
  int bad = 0;
  if (comm->me == 0) bad = PvdSeries(vtk_prefix_).write_empty() ? 0 : 1;
  MPI_Bcast(&bad, 1, MPI_INT, 0, world);
  if (bad) {
    const std::string msg = std::string(kStyle) + ": cannot open '" + vtk_prefix_ +
                            ".pvd' (vtk prefix) for writing (" + std::strerror(errno) +
                            "; does the directory exist and is it writable?)";
    error->all(FLERR, msg.c_str());
  }
  crack_series_ = new PvdSeries(vtk_prefix_);
  return 3;
}

void FixSoftbondCracks::close_series() {
  collect();
  if (crack_series_ && last_series_step_ != update->ntimestep) write_crack_vtk();
}

namespace {

// Doubles per bond segment in the gather of write_bond_vtk.
constexpr int kSegmentDoubles = 20;

void pack_segment(const BondSegment &s, double *out) {
  const double v[kSegmentDoubles] = {
      s.x1_m[0],           s.x1_m[1],          s.x1_m[2],           s.x2_m[0],
      s.x2_m[1],           s.x2_m[2],          s.softened,          s.damage,
      double(s.id1),       double(s.id2),      s.normal_force_N,    s.shear_force_N[0],
      s.shear_force_N[1],  s.shear_force_N[2], s.bend_moment_Nm[0], s.bend_moment_Nm[1],
      s.bend_moment_Nm[2], s.twist_moment_Nm,  s.normal_stress_Pa,  s.shear_stress_Pa};
  std::memcpy(out, v, sizeof(v));
}

// A named cell array of components values per bond, taken from the gathered segments at
// offset first.
vtkSmartPointer<vtkDoubleArray> segment_array(const std::vector<double> &all, const char *name,
                                              int first, int components) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  for (size_t k = 0; k < all.size(); k += kSegmentDoubles) a->InsertNextTuple(&all[k + first]);
  return a;
}

// Gathered segments in (id1, id2) order, so that a frame does not depend on the MPI layout.
void sort_segments(std::vector<double> &all) {
  const size_t n = all.size() / kSegmentDoubles;
  std::vector<size_t> order(n);
  for (size_t k = 0; k < n; ++k) order[k] = k;
  auto ids = [&](size_t k) {
    return std::make_pair(all[k * kSegmentDoubles + 8], all[k * kSegmentDoubles + 9]);
  };
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return ids(a) < ids(b); });
  std::vector<double> sorted(all.size());
  for (size_t k = 0; k < n; ++k)
    std::copy(&all[order[k] * kSegmentDoubles], &all[order[k] * kSegmentDoubles] + kSegmentDoubles,
              &sorted[k * kSegmentDoubles]);
  all.swap(sorted);
}

}  // namespace

void FixSoftbondCracks::write_bond_vtk() {
  const std::vector<BondSegment> segments = store_->segments();
  std::vector<double> local(segments.size() * kSegmentDoubles);
  for (size_t b = 0; b < segments.size(); ++b)
    pack_segment(segments[b], &local[b * kSegmentDoubles]);
  std::vector<double> all = gather_to_root(world, local);
  if (comm->me != 0) return;
  sort_segments(all);
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto softened = vtkSmartPointer<vtkIntArray>::New();
  auto ids = vtkSmartPointer<vtkIntArray>::New();
  softened->SetName("softened");
  ids->SetName("ids");
  ids->SetNumberOfComponents(2);
  for (size_t k = 0; k < all.size(); k += kSegmentDoubles) {
    const vtkIdType pts[2] = {points->InsertNextPoint(&all[k]),
                              points->InsertNextPoint(&all[k + 3])};
    lines->InsertNextCell(2, pts);
    softened->InsertNextValue(static_cast<int>(all[k + 6]));
    const int pair[2] = {static_cast<int>(all[k + 8]), static_cast<int>(all[k + 9])};
    ids->InsertNextTypedTuple(pair);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetLines(lines);
  vtkCellData *cells = poly->GetCellData();
  cells->AddArray(softened);
  cells->AddArray(ids);
  cells->AddArray(segment_array(all, "damage", 7, 1));
  cells->AddArray(segment_array(all, "fn_N", 10, 1));
  cells->AddArray(segment_array(all, "fs_N", 11, 3));
  cells->AddArray(segment_array(all, "mb_Nm", 14, 3));
  cells->AddArray(segment_array(all, "mt_Nm", 17, 1));
  cells->AddArray(segment_array(all, "sigma_Pa", 18, 1));
  cells->AddArray(segment_array(all, "tau_Pa", 19, 1));
  auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  writer->SetFileName(bond_series_->add(update->ntimestep, sim_time_s()).c_str());
  writer->SetInputData(poly);
  writer->Write();
}

double FixSoftbondCracks::compute_vector(int k) {
  collect();
  switch (k) {
    case 0:
      return bonds_intact_;
    case 1:
      return bonds_softening_;
    case 2:
      return n_tensile_;
    case 3:
      return n_shear_;
    case 4:
      return n_tensile_ + n_shear_;
    case 5:
      return double(store_->installed());
    default:
      return n_ties_;
  }
}

// Restart record: {n_tensile, n_shear, step, time_s, n_ties, n_events, kPacked,
// events (kPacked doubles each)}.  Collective: write_restart runs on every
// rank; only rank 0 writes.
void FixSoftbondCracks::write_restart(FILE *fp) {
  collect();
  if (comm->me != 0) return;
  std::vector<double> list = {n_tensile_,     n_shear_, double(update->ntimestep),
                              sim_time_s(),   n_ties_,  double(all_.size()),
                              double(kPacked)};
  list.resize(kRestartHead + all_.size() * kPacked);
  for (size_t e = 0; e < all_.size(); ++e) pack(all_[e], &list[kRestartHead + e * kPacked]);
  const int size = static_cast<int>(list.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list.data(), sizeof(double), list.size(), fp);
}

// Called after the constructor when a restart file holds this fix's ID.  The
// table is rewritten to hold exactly the cracks up to the restart step (rows
// a later, killed run had appended are dropped), and the VTK series
// continues with them.
void FixSoftbondCracks::restart(char *buf) {
  const double *list = reinterpret_cast<const double *>(buf);
  if (list[6] != kPacked)
    error->all(FLERR,
               "fix softbond/cracks: the restart file's crack records were written by another "
               "version of this fix; continue with the version that wrote it");
  n_tensile_ = list[0];
  n_shear_ = list[1];
  restart_step_ = list[2];
  restart_time_s_ = list[3];
  n_ties_ = list[4];
  all_.clear();
  if (comm->me != 0) return;
  const size_t n = static_cast<size_t>(list[5]);
  for (size_t e = 0; e < n; ++e) all_.push_back(unpack(&list[kRestartHead + e * kPacked]));
  if (csv_) rewrite_csv();
}

// header + all_, written to F.tmp and renamed over F.
void FixSoftbondCracks::rewrite_csv() {
  fclose(csv_);
  csv_ = nullptr;
  const std::string tmp = csv_path_ + ".tmp";
  FILE *out = fopen(tmp.c_str(), "w");
  bool ok = out != nullptr;
  if (ok) {
    std::string text = csv_header();
    for (const BreakEvent &e : all_) text += csv_row(e);
    ok = fwrite(text.data(), 1, text.size(), out) == text.size();
    ok = fclose(out) == 0 && ok;
    ok = ok && std::rename(tmp.c_str(), csv_path_.c_str()) == 0;
  }
  if (ok) csv_ = fopen(csv_path_.c_str(), "a");
  if (!csv_) {
    const std::string msg = std::string(kStyle) + ": cannot rewrite file '" + csv_path_ +
                            "' after read_restart: " + std::strerror(errno);
    error->one(FLERR, msg.c_str());
  }
}

}  // namespace softbond
