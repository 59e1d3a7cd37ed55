// Reading an input file whole, the one way every reader (YAML, URDF, certificates, hashing)
// takes: only regular files, at most `max_bytes`, and every failure an InputError naming the
// file and what to do. Devices, FIFOs and directories are refused before they are opened (a
// FIFO or /dev/zero would block or never end), and a read that fails part-way (/proc/self/mem)
// is an error, never a truncated input.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

namespace fbv {

// Caps: far above any real input (the largest shipped certificate is 0.2 MB, the Jaco URDF
// 40 kB), low enough that a hostile input cannot exhaust memory.
inline constexpr std::size_t kMaxModelFileBytes = 16u << 20;        // YAML, URDF
inline constexpr std::size_t kMaxCertificateFileBytes = 512u << 20;  // certificates

// `what` names the file's role in messages ("model file", "certificate", ...).
std::string read_input_file(const std::filesystem::path& file, std::size_t max_bytes, const std::string& what);

}  // namespace fbv
