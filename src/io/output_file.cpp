#include "fbv/io/output_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "fbv/io/input_error.hpp"

namespace fbv {

namespace {

std::filesystem::path folder_of(const std::filesystem::path& file) {
  return file.parent_path().empty() ? "." : file.parent_path();
}

std::string missing_folder(const std::filesystem::path& folder) {
  std::error_code ec;
  if (std::filesystem::exists(folder, ec)) return folder.string() + " is a file, not a folder";
  return "the folder " + folder.string() + " does not exist; create it first";
}

}  // namespace

void require_output_folder_of(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder_of(file), ec))
    throw InputError({file.string()}, "cannot write here: " + missing_folder(folder_of(file)));
}

void write_output_file(const std::filesystem::path& file, std::string_view text, const std::string& what) {
  const auto fail = [&](const std::string& why) {
    return InputError({file.string()}, "cannot write this " + what + ": " + why);
  };
  const std::filesystem::path folder = folder_of(file);
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) throw fail(missing_folder(folder));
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

void create_output_folder(const std::filesystem::path& folder, const std::string& what) {
  std::error_code created, probe;
  std::filesystem::create_directories(folder, created);
  if (std::filesystem::is_directory(folder, probe)) return;
  throw InputError({folder.string()}, "cannot create this " + what + " folder: " +
                                          (std::filesystem::exists(folder, probe) ? std::string("a file of that name is in the way")
                                                                                  : created.message()));
}

}  // namespace fbv
