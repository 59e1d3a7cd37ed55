#include "fbv/io/output_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "fbv/io/input_error.hpp"

namespace fbv {

void write_output_file(const std::filesystem::path& file, std::string_view text, const std::string& what) {
  const auto fail = [&](const std::string& why) {
    return InputError({file.string()}, "cannot write this " + what + ": " + why);
  };
  const std::filesystem::path folder = file.parent_path().empty() ? "." : file.parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) throw fail("the folder " + folder.string() + " does not exist; create it first");
  if (std::filesystem::is_directory(file, ec)) throw fail("it is a directory; name a file");
  std::string temporary = (folder / ("." + file.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) throw fail(std::strerror(errno));
  std::FILE* out = ::fdopen(fd, "wb");
  bool ok = out && std::fwrite(text.data(), 1, text.size(), out) == text.size();
  const int write_errno = errno;
  ok = (out ? std::fclose(out) == 0 : (::close(fd), false)) && ok;
  if (!ok) {
    std::remove(temporary.c_str());
    throw fail(std::strerror(write_errno ? write_errno : EIO));
  }
  // mkstemp creates the file 0600; an output is as readable as any file the user writes.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  std::filesystem::permissions(temporary, static_cast<std::filesystem::perms>(0666 & ~mask), ec);
  if (std::rename(temporary.c_str(), file.c_str()) != 0) {
    const int rename_errno = errno;
    std::remove(temporary.c_str());
    throw fail(std::strerror(rename_errno));
  }
}

}  // namespace fbv
