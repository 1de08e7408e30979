#pragma once
// Figures for papers: an SVG plot (io/svg_plot.hpp, report/plots.hpp) rendered to PDF (vector)
// or PNG (300 dpi) by librsvg and cairo, the format chosen by the file's extension.

#include <string>

namespace taut::io {

enum class FigureFormat { svg, pdf, png };

/// The format of a figure file from its extension (.svg, .pdf, .png); std::invalid_argument
/// naming the extensions otherwise.
FigureFormat figure_format_from_path(const std::string& path);

/// The SVG document as the bytes of a file of that format (the SVG itself for svg). The SVG's
/// width and height (in px, 96 per inch) give the page size; PNG is drawn at 300 dpi on white.
/// Throws std::invalid_argument when the SVG cannot be read.
std::string render_figure(const std::string& svg, FigureFormat format);

}  // namespace taut::io
