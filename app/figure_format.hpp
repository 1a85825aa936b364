#pragma once
// `sarbench plot --format`: the figures are SVG; PNG and PDF are that SVG
// converted by rsvg-convert (Debian librsvg2-bin), run without a shell.
#include <string>

namespace sarbench {

enum class PlotFormat { svg, png, pdf };

// `format` (svg, png or pdf) or, when empty, the extension of `out`
// (.png, .pdf; anything else is SVG). AnalysisInputError for another
// format, or for png/pdf when rsvg-convert is not on PATH (naming the
// package), before any figure is drawn.
PlotFormat plot_format_for(const std::string& format, const std::string& out);

// Converts `svg` and writes it to `out` ("-": stdout) through a temporary
// file beside it (nothing is left behind on failure); OutputError when
// the converter fails or the file cannot be written.
void write_converted_figure(const std::string& svg, PlotFormat format, const std::string& out);

}  // namespace sarbench
