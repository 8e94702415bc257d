// The bonds of one MPI rank in structure-of-arrays form (doc/ARCHITECTURE.md, "Where a bond
// lives"): per bond the atom IDs of its two particles (tag1 < tag2) and its BondHistory, each
// history field a column of its own, so that kBatchLanes consecutive bonds load straight into
// SIMD lanes (bond_batch.h). Columns are padded to a multiple of kBatchLanes with bonds at rest
// (state kStateNone), so a batch never reads past the end. No LIGGGHTS here: the store fix
// (fixes/fix_softbond_bonds.h) moves bonds between ranks and restart files with pack/unpack.
#pragma once

#include <array>
#include <vector>

#include "bond_history.h"

namespace softbond {

constexpr int kBatchLanes = 8;  // bonds per batch of the SIMD step [-]

class BondStore {
 public:
  // Doubles per packed bond: tag1, tag2 and the history row.
  static constexpr int kPackedDoubles = 2 + kBondHistoryDoubles;

  BondStore() { pad(); }

  int size() const { return n_; }
  int tag1(int b) const { return tag1_[b]; }
  int tag2(int b) const { return tag2_[b]; }
  // Column k (a BondHistory field, see field::) from bond 0; valid up to the padded size.
  double *column(int k) { return cols_[k].data(); }
  const double *column(int k) const { return cols_[k].data(); }
  double value(int k, int b) const { return cols_[k][b]; }

  BondHistory history(int b) const {
    BondHistory h;
    double *row = reinterpret_cast<double *>(&h);
    for (int k = 0; k < kBondHistoryDoubles; ++k) row[k] = cols_[k][b];
    return h;
  }
  void set_history(int b, const BondHistory &h) {
    const double *row = reinterpret_cast<const double *>(&h);
    for (int k = 0; k < kBondHistoryDoubles; ++k) cols_[k][b] = row[k];
  }
  void set_state(int b, double state) { cols_[field::kState][b] = state; }

  // Appends a bond; returns its index.
  int append(int tag1, int tag2, const BondHistory &h) {
    tag1_.push_back(tag1);
    tag2_.push_back(tag2);
    const int b = n_++;
    pad();
    set_history(b, h);
    return b;
  }

  // kPackedDoubles doubles of bond b into buf.
  void pack(int b, double *buf) const {
    buf[0] = tag1_[b];
    buf[1] = tag2_[b];
    for (int k = 0; k < kBondHistoryDoubles; ++k) buf[2 + k] = cols_[k][b];
  }
  // Appends the bond packed at buf; returns its index.
  int unpack(const double *buf) {
    BondHistory h;
    double *row = reinterpret_cast<double *>(&h);
    for (int k = 0; k < kBondHistoryDoubles; ++k) row[k] = buf[2 + k];
    return append(static_cast<int>(buf[0]), static_cast<int>(buf[1]), h);
  }

  // Keeps the bonds keep[0], keep[1], ... in that order (indices into the current store).
  void select(const std::vector<int> &keep) {
    std::vector<int> t1(keep.size()), t2(keep.size());
    for (size_t k = 0; k < keep.size(); ++k) {
      t1[k] = tag1_[keep[k]];
      t2[k] = tag2_[keep[k]];
    }
    for (auto &col : cols_) {
      std::vector<double> c(keep.size());
      for (size_t k = 0; k < keep.size(); ++k) c[k] = col[keep[k]];
      col.swap(c);
    }
    tag1_.swap(t1);
    tag2_.swap(t2);
    n_ = static_cast<int>(keep.size());
    pad();
  }

  void clear() { select({}); }

  // Entries of each column, padding included.
  int capacity() const { return static_cast<int>(cols_[0].size()); }

 private:
  // Columns sized to a multiple of kBatchLanes; entries past n_ are a unit bond at rest.
  void pad() {
    const size_t padded = (n_ + kBatchLanes - 1) / kBatchLanes * kBatchLanes + kBatchLanes;
    BondHistory rest{};
    rest.state = kStateNone;
    rest.ref_distance_m = 1.0;
    rest.normal_old[0] = 1.0;
    rest.sigma_c_Pa = rest.tau_c_Pa = 1.0;
    const double *row = reinterpret_cast<const double *>(&rest);
    for (int k = 0; k < kBondHistoryDoubles; ++k) cols_[k].resize(padded, row[k]);
    for (int k = 0; k < kBondHistoryDoubles; ++k)
      for (size_t b = n_; b < padded; ++b) cols_[k][b] = row[k];
  }

  int n_ = 0;
  std::vector<int> tag1_, tag2_;
  std::array<std::vector<double>, kBondHistoryDoubles> cols_;
};

}  // namespace softbond
