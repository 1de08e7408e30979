#pragma once
// Reading and writing curve files: VECT (Geomview/plCurve), TSV/XYZ (the atlas files), JSON.
// See docs/file-formats.md.

#include <string>

#include "taut/geom/link.hpp"

namespace taut::io {

enum class CurveFormat { vect, tsv, json };

/// "vect", "tsv" (also "xyz", "txt") or "json"; throws std::invalid_argument otherwise.
CurveFormat parse_format(const std::string& name);
const char* format_name(CurveFormat f);
/// Format from the file extension (.vect, .tsv/.xyz/.txt, .json); throws std::invalid_argument.
CurveFormat format_from_path(const std::string& path);

/// Parse text in a given format; `name` is used in error messages. Throws ParseError.
geom::Link read_vect(const std::string& text, const std::string& name);
geom::Link read_tsv(const std::string& text, const std::string& name);
geom::Link read_json(const std::string& text, const std::string& name);
geom::Link parse_curve(const std::string& text, CurveFormat format, const std::string& name);

/// VECT text of a link, coordinates to `digits` significant digits (17: exact doubles).
std::string write_vect(const geom::Link& link, int digits = 17);
std::string write_tsv(const geom::Link& link);
std::string write_json(const geom::Link& link);
std::string format_curve(const geom::Link& link, CurveFormat format);

/// The format of a curve file's text: VECT from its header, JSON from a leading '{' or '[',
/// otherwise TSV (for standard input, which has no extension).
CurveFormat detect_format(const std::string& text);

/// Reads a file ("-": standard input, its format from the text unless given), its format from the
/// extension unless given. The link is validated
/// (geom::validate_link) and problems are reported as ParseError naming the file. Throws
/// ParseError (also for an unreadable file).
geom::Link read_curve_file(const std::string& path);
geom::Link read_curve_file(const std::string& path, CurveFormat format);

/// Writes text to a file atomically (temporary file beside it, then rename), so a failed write
/// leaves no partial file. Refuses to replace an existing file unless overwrite is true. Throws
/// std::runtime_error.
void write_file_atomically(const std::string& path, const std::string& text, bool overwrite);

/// Writes atomically (temporary file, then rename). Refuses to replace an existing file unless
/// overwrite is true. Throws std::runtime_error.
void write_curve_file(const std::string& path, const geom::Link& link, CurveFormat format,
                      bool overwrite = false);

}  // namespace taut::io
