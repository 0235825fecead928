#pragma once
// Private to the io module: RAII ownership of an HDF5 identifier, and the steps every
// per-particle dataset read or write shares.
#include <hdf5.h>

#include <array>
#include <stdexcept>
#include <string>

namespace sisph::io_detail {

/// Owns one HDF5 identifier and closes it on scope exit. Destructors cannot report a failed close,
/// so the file itself (whose close flushes the data) is closed explicitly with close().
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer closer, const std::string& what) : id_(id), closer_(closer) {
    if (id_ < 0) throw std::runtime_error(what);
  }
  ~Handle() {
    if (id_ >= 0) closer_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  [[nodiscard]] hid_t get() const { return id_; }
  void close(const std::string& what) {
    const herr_t status = closer_(id_);
    id_ = -1;
    if (status < 0) throw std::runtime_error(what);
  }

 private:
  hid_t id_;
  Closer closer_;
};

inline void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error(what);
}

/// Selects this rank's rows [start, start + count) of a dataset's file space (nothing when it has
/// no rows, so that it still takes part in the collective call) and returns the matching memory
/// space. `rank` is 1 for scalar fields, 2 for fields with components.
inline Handle select_rows(hid_t filespace, int rank, const std::array<hsize_t, 2>& start,
                          const std::array<hsize_t, 2>& count, const std::string& what) {
  if (count[0] > 0)
    check(H5Sselect_hyperslab(filespace, H5S_SELECT_SET, start.data(), nullptr, count.data(),
                              nullptr),
          "H5Sselect_hyperslab failed for " + what);
  else
    check(H5Sselect_none(filespace), "H5Sselect_none failed for " + what);
  return Handle(H5Screate_simple(rank, count.data(), nullptr), H5Sclose,
                "H5Screate_simple (memory) failed for " + what);
}

}  // namespace sisph::io_detail
