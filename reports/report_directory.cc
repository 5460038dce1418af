#include "reports/report_directory.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "models/input_error.h"

namespace robocert::reports {
namespace {

namespace fs = std::filesystem;

void WriteFile(const fs::path& path, const std::string& text, const std::string& option) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out)
    throw InputError(option, "", "a writable directory",
                     path.string() + " (" + std::strerror(errno) + ")");
}

}  // namespace

void PrepareReportDirectory(const std::string& dir, const std::string& option) {
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir))
    throw InputError(option, "", "a writable directory",
                     dir + " (" + (error ? error.message() : "not a directory") + ")");
  const fs::path probe = fs::path(dir) / ".robocert-write-test";
  WriteFile(probe, "", option);
  fs::remove(probe, error);
}

void WriteReportDirectory(const std::string& dir, const Document& document,
                          const nlohmann::json& record, const std::string& option) {
  PrepareReportDirectory(dir, option);
  const fs::path base(dir);
  WriteFile(base / "report.html", RenderHtml(document), option);
  WriteFile(base / "report.md", RenderMarkdown(document), option);
  WriteFile(base / "record.json", record.dump(2) + "\n", option);
  for (const Section& section : document.sections)
    for (const Block& block : section.blocks)
      if (const auto* figure = std::get_if<Figure>(&block); figure && figure->plot.svg)
        WriteFile(base / (figure->plot.name + ".svg"), *figure->plot.svg, option);
}

}  // namespace robocert::reports
