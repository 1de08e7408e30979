#include "taut/io/curve_file.hpp"

#include <filesystem>
#include <cctype>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "taut/io/parse_error.hpp"

namespace taut::io {
namespace fs = std::filesystem;

CurveFormat parse_format(const std::string& name) {
  if (name == "vect") return CurveFormat::vect;
  if (name == "tsv" || name == "xyz" || name == "txt" || name == "csv") return CurveFormat::tsv;
  if (name == "json") return CurveFormat::json;
  throw std::invalid_argument("unknown curve format '" + name + "' (expected vect, tsv or json)");
}

const char* format_name(CurveFormat f) {
  switch (f) {
    case CurveFormat::vect:
      return "vect";
    case CurveFormat::tsv:
      return "tsv";
    case CurveFormat::json:
      return "json";
  }
  return "?";
}

CurveFormat format_from_path(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  if (ext.empty())
    throw std::invalid_argument(path + ": no file extension; give the format with --format");
  ext.erase(0, 1);
  for (auto& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return parse_format(ext);
}

geom::Link parse_curve(const std::string& with_bom, CurveFormat format, const std::string& name) {
  // A UTF-8 byte-order mark (editors on some systems write one) is no part of the data.
  const std::string bom = "\xEF\xBB\xBF";
  const std::string text = with_bom.rfind(bom, 0) == 0 ? with_bom.substr(bom.size()) : with_bom;
  switch (format) {
    case CurveFormat::vect:
      return read_vect(text, name);
    case CurveFormat::tsv:
      return read_tsv(text, name);
    case CurveFormat::json:
      return read_json(text, name);
  }
  throw std::invalid_argument("unknown curve format");
}

std::string format_curve(const geom::Link& link, CurveFormat format) {
  switch (format) {
    case CurveFormat::vect:
      return write_vect(link);
    case CurveFormat::tsv:
      return write_tsv(link);
    case CurveFormat::json:
      return write_json(link);
  }
  throw std::invalid_argument("unknown curve format");
}

namespace {

constexpr const char* kFormatList = "expected .vect, .tsv, .xyz, .txt, .csv or .json, or --format";

// The bytes of a file, or of standard input for "-".
std::string read_all(const std::string& path) {
  std::ostringstream buf;
  if (path == "-") {
    buf << std::cin.rdbuf();
    return buf.str();
  }
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw ParseError(path, 0, "expected a curve file, found a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 0, "cannot open the file for reading");
  buf << in.rdbuf();
  return buf.str();
}

geom::Link parsed_and_checked(const std::string& text, CurveFormat format, const std::string& path) {
  geom::Link link = parse_curve(text, format, path == "-" ? "<stdin>" : path);
  try {
    geom::validate_link(link);
  } catch (const std::invalid_argument& e) {
    throw ParseError(path == "-" ? "<stdin>" : path, 0, e.what());
  }
  return link;
}

}  // namespace

CurveFormat detect_format(const std::string& text) {
  size_t i = text.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;
  for (;;) {  // skip blank space and '#' comment lines
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i < text.size() && text[i] == '#') {
      i = text.find('\n', i);
      if (i == std::string::npos) i = text.size();
      continue;
    }
    break;
  }
  if (text.compare(i, 4, "VECT") == 0) return CurveFormat::vect;
  if (i < text.size() && (text[i] == '{' || text[i] == '[')) return CurveFormat::json;
  return CurveFormat::tsv;
}

geom::Link read_curve_file(const std::string& path) {
  if (path == "-") {
    const std::string text = read_all(path);
    return parsed_and_checked(text, detect_format(text), path);
  }
  const std::string ext = fs::path(path).extension().string();
  CurveFormat format{};
  try {
    format = format_from_path(path);
  } catch (const std::invalid_argument&) {
    throw ParseError(path, 0,
                     ext.empty() ? std::string("cannot tell the format: no file extension (") + kFormatList + ")"
                                 : "cannot tell the format of a '" + ext + "' file (" + kFormatList + ")");
  }
  return read_curve_file(path, format);
}

geom::Link read_curve_file(const std::string& path, CurveFormat format) {
  return parsed_and_checked(read_all(path), format, path);
}

void write_curve_file(const std::string& path, const geom::Link& link, CurveFormat format,
                      bool overwrite) {
  write_file_atomically(path, format_curve(link, format), overwrite);
}

void write_file_atomically(const std::string& path, const std::string& text, bool overwrite) {
  std::error_code ec;
  if (!overwrite && fs::exists(path, ec))
    throw std::runtime_error(path + ": exists; refusing to overwrite it");
  const std::string tmp = path + ".tmp-taut";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot open for writing");
    out << text;
    out.close();
    if (!out) {  // a full disk: no half-written file stays behind
      fs::remove(tmp, ec);
      throw std::runtime_error(path + ": write failed (disk full?)");
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error(path + ": cannot move the written file into place");
  }
}

}  // namespace taut::io
