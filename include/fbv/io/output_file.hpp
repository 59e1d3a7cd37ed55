// Writing an output file (certificate, report, figure, JSON), the one way every writer takes:
// the text goes to a temporary file beside the target, which is then renamed over it, so a
// failure leaves no partial file; every failure is an InputError naming the path and what to do
// (a missing folder, no permission, a full disk), never a silent success.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace fbv {

// `what` names the file's role in messages ("certificate", "report", ...).
void write_output_file(const std::filesystem::path& file, std::string_view text, const std::string& what);

// The check write_output_file makes first, for commands to make before a long search, so that a
// mistyped folder does not cost the search: an InputError naming `file` unless its folder exists.
void require_output_folder_of(const std::filesystem::path& file);

// An output folder (region --out, tune --figures, simulate --csv), created with its parents if
// missing; an InputError naming it when it cannot be (a file in the way, no permission).
void create_output_folder(const std::filesystem::path& folder, const std::string& what);

}  // namespace fbv
