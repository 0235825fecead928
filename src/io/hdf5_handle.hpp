#pragma once
// Private to the io module: RAII ownership of an HDF5 identifier.
#include <hdf5.h>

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

}  // namespace sisph::io_detail
