// Writing reports to files, the format from the file's extension.
#include "fbv/io/input_error.hpp"
#include "fbv/io/output_file.hpp"
#include "fbv/report/report.hpp"

namespace fbv::report {
namespace {

void write_text(const std::filesystem::path& file, const std::string& text) { write_output_file(file, text, "report"); }

}  // namespace

Format format_of(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".md") return Format::kMarkdown;
  if (ext == ".html" || ext == ".htm") return Format::kHtml;
  if (ext == ".xml") return Format::kJunit;
  throw InputError({file.string()}, "unknown report format '" + ext +
                                        "': name the file .md (Markdown), .html (one self-contained page) or .xml (JUnit)");
}

void write_report(const std::filesystem::path& file, const Result& r, const std::vector<Figure>& figures) {
  switch (format_of(file)) {
    case Format::kJunit: write_text(file, junit_report(r)); return;
    case Format::kHtml: write_text(file, html_report(report_document(r, figures))); return;
    case Format::kMarkdown: {
      const Document d = report_document(r, figures);
      const std::string stem = file.stem().string();
      write_text(file, markdown_report(d, stem));
      int i = 0;
      for (const auto& s : d.sections)
        for (const auto& f : s.figures)
          write_text(file.parent_path() / figure_file_name(stem, ++i), f.svg + "\n");
      return;
    }
  }
}

}  // namespace fbv::report
