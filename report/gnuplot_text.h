#pragma once
// Text for gnuplot scripts, shared by `roadrig plot` and `roadrig report`: quoting, and the two
// outputs every figure is written to (PNG drawn by cairo, SVG) at one fixed size. Pure: builds
// strings only; running gnuplot is the CLI's business.

#include <string>

namespace roadrig::report {

/// Size of every figure, in pixels (PNG) and SVG user units.
inline constexpr int kFigureWidthPx = 1000;
inline constexpr int kFigureHeightPx = 600;

/// `text` as a gnuplot single-quoted string: nothing inside is interpreted except '' for '.
std::string GnuplotQuote(const std::string& text);

/// A label or title for a script: `text` quoted, marked `noenhanced` so that an underscore in a
/// name (a_y, k_both) stays an underscore instead of starting a subscript. (Plain text is set per
/// element, not for the terminal: a noenhanced SVG terminal names its curves gnuplot_plot_N
/// instead of by their titles.)
std::string GnuplotText(const std::string& text);

/// Script lines that send the next plot to the PNG file `path` (pngcairo, fixed size).
std::string PngOutput(const std::string& path);

/// The same for an SVG file.
std::string SvgOutput(const std::string& path);

}  // namespace roadrig::report
