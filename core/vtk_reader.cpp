#include "core/vtk_reader.h"

#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "core/error.h"

namespace simchair {
namespace {

std::string ReadAll(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open the file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The value of attribute `name` in the tag text (empty if absent).
std::string Attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const std::size_t at = tag.find(key);
  if (at == std::string::npos) return {};
  const std::size_t begin = at + key.size();
  return tag.substr(begin, tag.find('"', begin) - begin);
}

struct ArrayTag {
  std::string tag;      // the <DataArray ...> text
  std::string ascii;    // its text content (ASCII files)
};

class VtuFile {
 public:
  explicit VtuFile(const std::filesystem::path& file) : file_(file), text_(ReadAll(file)) {
    const std::size_t head = text_.find("<AppendedData");
    if (head != std::string::npos) appended_ = text_.find('_', text_.find('>', head)) + 1;
    const std::string vtk = Tag(text_.find("<VTKFile"));
    binary_ = appended_ != 0;
    if (binary_ && (Attribute(vtk, "header_type") != "UInt64" || Attribute(vtk, "compressor") != "vtkZLibDataCompressor"))
      Fail("expected header_type=\"UInt64\" and compressor=\"vtkZLibDataCompressor\" (as simchair writes)");
  }
  std::size_t Find(const std::string& what) const { return text_.find(what); }
  [[noreturn]] void Fail(const std::string& what) const { throw InputError(file_.string() + ": " + what); }
  std::string Tag(std::size_t at) const {
    if (at == std::string::npos || (appended_ != 0 && at >= appended_)) Fail("not a simchair .vtu file");
    return text_.substr(at, text_.find('>', at) - at + 1);
  }
  // The arrays inside <section> ... </section> (before the appended data).
  std::vector<ArrayTag> Arrays(const std::string& section) const {
    std::vector<ArrayTag> arrays;
    const std::size_t begin = text_.find("<" + section);
    const std::size_t end = text_.find("</" + section + ">", begin);
    if (begin == std::string::npos || end == std::string::npos) return arrays;
    for (std::size_t at = text_.find("<DataArray", begin); at < end; at = text_.find("<DataArray", at + 1)) {
      ArrayTag a{Tag(at), {}};
      if (a.tag.back() == '>' && a.tag[a.tag.size() - 2] != '/') {
        const std::size_t content = at + a.tag.size();
        a.ascii = text_.substr(content, text_.find("</DataArray>", content) - content);
      }
      arrays.push_back(std::move(a));
    }
    return arrays;
  }
  // The array's values as doubles.
  std::vector<double> Values(const ArrayTag& a) const {
    const std::string type = Attribute(a.tag, "type");
    std::vector<double> v;
    if (!binary_ || Attribute(a.tag, "format") == "ascii") {
      std::istringstream s(a.ascii);
      for (double x; s >> x;) v.push_back(x);
      return v;
    }
    const std::string bytes = Inflate(std::stoull(Attribute(a.tag, "offset")));
    auto take = [&](auto sample) {
      using T = decltype(sample);
      if (bytes.size() % sizeof(T) != 0) Fail("array '" + Attribute(a.tag, "Name") + "' has a partial value");
      for (std::size_t i = 0; i < bytes.size(); i += sizeof(T)) {
        T x;
        std::memcpy(&x, bytes.data() + i, sizeof(T));
        v.push_back(static_cast<double>(x));
      }
    };
    if (type == "Float64") take(double{});
    else if (type == "Float32") take(float{});
    else if (type == "Int32") take(std::int32_t{});
    else if (type == "UInt8") take(std::uint8_t{});
    else Fail("array type '" + type + "' is not one simchair writes");
    return v;
  }

 private:
  std::uint64_t Word(std::size_t at) const {
    if (at + 8 > text_.size()) Fail("the appended data ends inside a block header");
    std::uint64_t w;
    std::memcpy(&w, text_.data() + at, 8);
    return w;
  }
  // vtkZLibDataCompressor blocks at `offset` in the appended data (vtk_writer.cpp ZlibBlocks).
  std::string Inflate(std::uint64_t offset) const {
    const std::size_t at = appended_ + offset;
    const std::uint64_t blocks = Word(at), block = Word(at + 8), last = Word(at + 16);
    std::size_t data = at + 24 + 8 * blocks;
    std::string out;
    for (std::uint64_t b = 0; b < blocks; ++b) {
      const std::uint64_t compressed = Word(at + 24 + 8 * b);
      uLongf size = static_cast<uLongf>(b + 1 == blocks && last != 0 ? last : block);
      std::string raw(size, '\0');
      if (data + compressed > text_.size() ||
          uncompress(reinterpret_cast<Bytef*>(raw.data()), &size, reinterpret_cast<const Bytef*>(text_.data() + data),
                     static_cast<uLong>(compressed)) != Z_OK)
        Fail("a zlib block of the appended data does not decompress");
      out.append(raw.data(), size);
      data += compressed;
    }
    return out;
  }
  std::filesystem::path file_;
  std::string text_;
  std::size_t appended_ = 0;   // first byte of the appended data (after '_'), 0: none
  bool binary_ = false;
};

Eigen::MatrixXd AsRows(const std::vector<double>& v, int components, std::size_t rows, const VtuFile& f,
                       const std::string& name) {
  if (components < 1 || v.size() != rows * static_cast<std::size_t>(components))
    f.Fail("array '" + name + "' has " + std::to_string(v.size()) + " values, expected " + std::to_string(rows) +
           " x " + std::to_string(components));
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows), components);
  for (std::size_t r = 0; r < rows; ++r)
    for (int c = 0; c < components; ++c) m(static_cast<Eigen::Index>(r), c) = v[r * components + c];
  return m;
}

std::vector<VtkField> Fields(const VtuFile& f, const std::string& section, std::size_t rows) {
  std::vector<VtkField> fields;
  for (const ArrayTag& a : f.Arrays(section)) {
    const std::string name = Attribute(a.tag, "Name");
    const std::string n = Attribute(a.tag, "NumberOfComponents");
    const VtkPrecision precision = Attribute(a.tag, "type") == "Float32" ? VtkPrecision::kFloat32 : VtkPrecision::kFloat64;
    fields.push_back({name, AsRows(f.Values(a), n.empty() ? 1 : std::stoi(n), rows, f, name), precision});
  }
  return fields;
}

}  // namespace

namespace {

VtkUnstructuredGrid ReadVtuFile(const VtuFile& f) {
  const std::string piece = f.Tag(f.Find("<Piece"));
  const std::size_t n_points = std::stoull(Attribute(piece, "NumberOfPoints"));
  const std::size_t n_cells = std::stoull(Attribute(piece, "NumberOfCells"));
  VtkUnstructuredGrid grid;
  const std::vector<ArrayTag> points = f.Arrays("Points");
  if (points.size() != 1) f.Fail("expected one <Points> array");
  grid.points = AsRows(f.Values(points[0]), 3, n_points, f, "Points");
  std::map<std::string, std::vector<double>> cells;
  for (const ArrayTag& a : f.Arrays("Cells")) cells[Attribute(a.tag, "Name")] = f.Values(a);
  const auto& connectivity = cells["connectivity"];
  const auto& offsets = cells["offsets"];
  const auto& types = cells["types"];
  if (offsets.size() != n_cells || types.size() != n_cells) f.Fail("the <Cells> arrays do not match NumberOfCells");
  std::size_t begin = 0;
  for (std::size_t c = 0; c < n_cells; ++c) {
    const auto end = static_cast<std::size_t>(offsets[c]);
    if (end < begin || end > connectivity.size()) f.Fail("cell " + std::to_string(c) + "'s offset is out of range");
    std::vector<int> cell;
    for (std::size_t k = begin; k < end; ++k) {
      const int p = static_cast<int>(connectivity[k]);
      if (p < 0 || static_cast<std::size_t>(p) >= n_points) f.Fail("cell " + std::to_string(c) + " names a missing point");
      cell.push_back(p);
    }
    grid.cells.push_back(std::move(cell));
    grid.cell_types.push_back(static_cast<VtkCellType>(static_cast<int>(types[c])));
    begin = end;
  }
  grid.point_data = Fields(f, "PointData", n_points);
  grid.cell_data = Fields(f, "CellData", n_cells);
  return grid;
}

}  // namespace

VtkUnstructuredGrid ReadVtu(const std::filesystem::path& file) {
  const VtuFile f(file);
  try {
    return ReadVtuFile(f);
  } catch (const std::logic_error& e) {   // a count or offset that is not a number
    f.Fail(std::string("not a simchair .vtu file (") + e.what() + ")");
  }
}

std::vector<PvdEntry> ReadPvd(const std::filesystem::path& file) {
  const std::string text = ReadAll(file);
  std::vector<PvdEntry> entries;
  for (std::size_t at = text.find("<DataSet"); at != std::string::npos; at = text.find("<DataSet", at + 1)) {
    const std::string tag = text.substr(at, text.find('>', at) - at + 1);
    const std::string time = Attribute(tag, "timestep"), name = Attribute(tag, "file");
    if (time.empty() || name.empty()) throw InputError(file.string() + ": a <DataSet> without timestep or file");
    try {
      entries.push_back({std::stod(time), name});
    } catch (const std::logic_error&) {
      throw InputError(file.string() + ": timestep \"" + time + "\" is not a number");
    }
  }
  return entries;
}

}  // namespace simchair
