#include "fbv/io/input_file.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <system_error>

#include "fbv/io/input_error.hpp"

namespace fbv {

std::string read_input_file(const std::filesystem::path& file, std::size_t max_bytes, const std::string& what) {
  const auto fail = [&](const std::string& why) { return InputError({file.string()}, "cannot read this " + what + ": " + why); };
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) throw fail("no such file; check the path");
  if (std::filesystem::is_directory(status)) throw fail("it is a directory; name a file");
  if (!std::filesystem::is_regular_file(status)) throw fail("it is not a regular file (a device, FIFO or socket); name a file");
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen(file.c_str(), "rb"), &std::fclose);
  if (!in) throw fail(std::strerror(errno));
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const std::size_t n = std::fread(buffer, 1, sizeof buffer, in.get());
    if (n > 0) {
      if (text.size() + n > max_bytes)
        throw fail(fmt::format("it is larger than {} MiB, far more than any real {}", max_bytes >> 20, what));
      text.append(buffer, n);
    }
    if (n < sizeof buffer) {
      if (std::ferror(in.get())) throw fail(std::string("read error (") + std::strerror(errno) + ")");
      break;
    }
  }
  return text;
}

}  // namespace fbv
