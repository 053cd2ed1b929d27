#pragma once
// BinaryFileReader: a binary file read front to back into values and vectors, straight from the
// file into them (the tables' caches are 75-86 MB: no copy of the file's bytes on the way), each
// read checked against the bytes the file has left. What the file holds is named in its errors:
// InputError "<file>: cannot open <what>" or "<file>: truncated <what>".
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace skyrender {

class BinaryFileReader {
 public:
  BinaryFileReader(const std::filesystem::path& file, std::string what);

  void take(void* p, std::size_t n);
  template <class T>
  T get() {
    T v;
    take(&v, sizeof(T));
    return v;
  }
  // n values of T (the count checked against the bytes left before anything is allocated).
  template <class T>
  std::vector<T> get_vector(std::uint64_t n) {
    if (n > left_ / sizeof(T)) throw_truncated();
    std::vector<T> v(n);
    take(static_cast<void*>(v.data()), n * sizeof(T));
    return v;
  }

  std::uintmax_t left() const { return left_; }
  const std::string& origin() const { return origin_; }

 private:
  std::string origin_, what_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
  std::uintmax_t left_ = 0;
  [[noreturn]] void throw_truncated() const;
};

}  // namespace skyrender
