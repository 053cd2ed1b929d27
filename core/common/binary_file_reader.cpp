#include "core/common/binary_file_reader.h"

#include <system_error>

#include "core/common/error.h"

namespace skyrender {

BinaryFileReader::BinaryFileReader(const std::filesystem::path& file, std::string what)
    : origin_(file.string()), what_(std::move(what)), file_(std::fopen(origin_.c_str(), "rb"), &std::fclose) {
  std::error_code ec;
  if (file_) left_ = std::filesystem::file_size(file, ec);
  if (!file_ || ec) throw InputError(origin_ + ": cannot open " + what_);
}

void BinaryFileReader::take(void* p, std::size_t n) {
  if (n > left_ || std::fread(p, 1, n, file_.get()) != n) throw_truncated();
  left_ -= n;
}

void BinaryFileReader::throw_truncated() const { throw InputError(origin_ + ": truncated " + what_); }

}  // namespace skyrender
