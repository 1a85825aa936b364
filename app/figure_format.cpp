#include "app/figure_format.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include "analysis/analysis_error.hpp"
#include "result_format/output_error.hpp"

extern char** environ;

namespace sarbench {

namespace fs = std::filesystem;

namespace {

const char* const kConverter = "rsvg-convert";

std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::string dirs = path;
  for (std::size_t a = 0; a <= dirs.size();) {
    std::size_t b = dirs.find(':', a);
    if (b == std::string::npos) b = dirs.size();
    const fs::path candidate = fs::path(b > a ? dirs.substr(a, b - a) : ".") / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    a = b + 1;
  }
  return "";
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string format_name(PlotFormat f) { return f == PlotFormat::png ? "png" : f == PlotFormat::pdf ? "pdf" : "svg"; }

}  // namespace

PlotFormat plot_format_for(const std::string& format, const std::string& out) {
  PlotFormat f = PlotFormat::svg;
  if (format.empty()) {
    const std::string ext = lower(fs::path(out).extension().string());
    f = ext == ".png" ? PlotFormat::png : ext == ".pdf" ? PlotFormat::pdf : PlotFormat::svg;
  } else if (format == "png") {
    f = PlotFormat::png;
  } else if (format == "pdf") {
    f = PlotFormat::pdf;
  } else if (format != "svg") {
    throw AnalysisInputError("--format \"" + format + "\": unknown figure format (use svg, png or pdf)");
  }
  if (f != PlotFormat::svg && find_on_path(kConverter).empty())
    throw AnalysisInputError("--format " + format_name(f) + ": " + kConverter +
                             " not found on PATH (install the Debian package librsvg2-bin)");
  return f;
}

void write_converted_figure(const std::string& svg, PlotFormat format, const std::string& out) {
  const bool to_stdout = out.empty() || out == "-";
  // The SVG and the converted figure beside the output, renamed into place.
  const fs::path target = to_stdout ? fs::temp_directory_path() / "sarbench-figure" : fs::path(out);
  const std::string stem = target.string() + ".tmp" + std::to_string(::getpid());
  const fs::path svg_file = stem + ".svg", converted = stem + "." + format_name(format);
  auto cleanup = [&] {
    std::error_code ec;
    fs::remove(svg_file, ec);
    fs::remove(converted, ec);
  };
  {
    std::ofstream f(svg_file, std::ios::binary);
    f << svg;
    if (!f.flush()) {
      cleanup();
      throw OutputError(out + ": cannot write beside it (" + svg_file.string() + ")");
    }
  }
  const std::string converter = find_on_path(kConverter);
  std::vector<std::string> args = {converter, "-f", format_name(format), "-o", converted.string(), svg_file.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // A PDF's creation date from SOURCE_DATE_EPOCH (0 unless set): the same
  // figure gives the same bytes.
  std::vector<char*> env;
  bool dated = false;
  for (char** e = environ; *e; ++e) {
    dated = dated || std::string(*e).rfind("SOURCE_DATE_EPOCH=", 0) == 0;
    env.push_back(*e);
  }
  std::string epoch = "SOURCE_DATE_EPOCH=0";
  if (!dated) env.push_back(epoch.data());
  env.push_back(nullptr);
  pid_t pid = 0;
  int status = 0;
  const int spawned = posix_spawn(&pid, converter.c_str(), nullptr, nullptr, argv.data(), env.data());
  if (spawned != 0 || waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    cleanup();
    throw OutputError(out + ": " + kConverter + " failed to convert the figure to " + format_name(format));
  }
  std::error_code ec;
  fs::remove(svg_file, ec);
  if (to_stdout) {
    std::ifstream in(converted, std::ios::binary);
    std::cout << in.rdbuf();
    cleanup();
    return;
  }
  fs::rename(converted, target, ec);
  if (ec) {
    cleanup();
    throw OutputError(out + ": cannot write: " + ec.message());
  }
}

}  // namespace sarbench
