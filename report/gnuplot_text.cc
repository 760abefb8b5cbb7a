#include "report/gnuplot_text.h"

namespace roadrig::report {

std::string GnuplotQuote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') out += '\'';
    out += c;
  }
  return out + "'";
}

std::string GnuplotText(const std::string& text) { return GnuplotQuote(text) + " noenhanced"; }

std::string PngOutput(const std::string& path) {
  return "set terminal pngcairo size " + std::to_string(kFigureWidthPx) + "," +
         std::to_string(kFigureHeightPx) + " font 'sans,10' background '#ffffff'\n" +
         "set output " + GnuplotQuote(path) + "\n";
}

std::string SvgOutput(const std::string& path) {
  return "set terminal svg size " + std::to_string(kFigureWidthPx) + "," +
         std::to_string(kFigureHeightPx) + " fixed font 'sans,10' background '#ffffff'\n" +
         "set output " + GnuplotQuote(path) + "\n";
}

}  // namespace roadrig::report
