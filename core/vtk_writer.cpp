#include "core/vtk_writer.h"

#include <zlib.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"

namespace simchair {
namespace {

static_assert(std::endian::native == std::endian::little, "the .vtu files declare byte_order=\"LittleEndian\"");

// One DataArray before encoding: its XML attributes and its values in VTK's
// tuple order (the components of one point or cell together).
struct VtkArray {
  std::string attributes;  // type, Name, NumberOfComponents
  std::string bytes;       // the values' little-endian bytes
  std::string ascii;       // the same values as text
};

// The shortest text that reads back as the same double (to_chars: several
// times faster than a stream's printf path, and exact).
void AppendNumber(std::string& out, double v) {
  char buffer[32];
  out.append(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr - buffer);
}

template <typename T>
void AppendBytes(std::string& out, T v) {
  char raw[sizeof(T)];
  std::memcpy(raw, &v, sizeof(T));
  out.append(raw, sizeof(T));
}

VtkArray FieldArray(const VtkField& field, Eigen::Index expected_rows, const char* where) {
  if (field.values.rows() != expected_rows)
    throw std::logic_error(std::string("WriteVtu: ") + where + " field '" + field.name + "' has " +
                           std::to_string(field.values.rows()) + " rows, expected " + std::to_string(expected_rows));
  const bool single = field.precision == VtkPrecision::kFloat32;
  VtkArray a;
  a.attributes = std::string("type=\"") + (single ? "Float32" : "Float64") + "\" Name=\"" + field.name +
                 "\" NumberOfComponents=\"" + std::to_string(field.values.cols()) + "\"";
  for (Eigen::Index r = 0; r < field.values.rows(); ++r) {
    a.ascii += "         ";
    for (Eigen::Index c = 0; c < field.values.cols(); ++c) {
      const double v = std::isfinite(field.values(r, c)) ? field.values(r, c) : 0.0;
      a.ascii += ' ';
      AppendNumber(a.ascii, v);
      if (single)
        AppendBytes(a.bytes, static_cast<float>(v));
      else
        AppendBytes(a.bytes, v);
    }
    a.ascii += '\n';
  }
  return a;
}

VtkArray PointArray(const Eigen::MatrixX3d& points) {
  VtkArray a;
  a.attributes = "type=\"Float64\" NumberOfComponents=\"3\"";
  for (Eigen::Index r = 0; r < points.rows(); ++r) {
    a.ascii += "         ";
    for (Eigen::Index c = 0; c < 3; ++c) {
      a.ascii += ' ';
      AppendNumber(a.ascii, points(r, c));
      AppendBytes(a.bytes, points(r, c));
    }
    a.ascii += '\n';
  }
  return a;
}

// connectivity, offsets, types.
std::vector<VtkArray> CellArrays(const VtkUnstructuredGrid& grid) {
  VtkArray connectivity, offsets, types;
  // Int32 (VTK reads either): the models have far fewer than 2^31 points.
  connectivity.attributes = "type=\"Int32\" Name=\"connectivity\"";
  offsets.attributes = "type=\"Int32\" Name=\"offsets\"";
  types.attributes = "type=\"UInt8\" Name=\"types\"";
  std::int32_t offset = 0;
  offsets.ascii = types.ascii = "         ";
  for (std::size_t i = 0; i < grid.cells.size(); ++i) {
    connectivity.ascii += "         ";
    for (int p : grid.cells[i]) {
      if (p < 0 || p >= grid.points.rows()) throw std::logic_error("WriteVtu: cell refers to a missing point");
      connectivity.ascii += ' ' + std::to_string(p);
      AppendBytes(connectivity.bytes, static_cast<std::int32_t>(p));
    }
    connectivity.ascii += '\n';
    offset += static_cast<std::int32_t>(grid.cells[i].size());
    offsets.ascii += ' ' + std::to_string(offset);
    AppendBytes(offsets.bytes, offset);
    const int type = static_cast<int>(grid.cell_types[i]);
    types.ascii += ' ' + std::to_string(type);
    AppendBytes(types.bytes, static_cast<std::uint8_t>(type));
  }
  offsets.ascii += '\n';
  types.ascii += '\n';
  return {connectivity, offsets, types};
}

// vtkZLibDataCompressor's layout with header_type UInt64: the number of
// blocks, the uncompressed block size, the size of the last block if partial
// (0 if full), each block's compressed size; then the compressed blocks.
std::string ZlibBlocks(const std::string& bytes) {
  constexpr std::size_t kBlock = 32768;
  const std::size_t blocks = (bytes.size() + kBlock - 1) / kBlock;
  std::string header, data;
  AppendBytes(header, static_cast<std::uint64_t>(blocks));
  AppendBytes(header, static_cast<std::uint64_t>(kBlock));
  AppendBytes(header, static_cast<std::uint64_t>(bytes.size() % kBlock));
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::size_t size = std::min(kBlock, bytes.size() - b * kBlock);
    uLongf compressed_size = compressBound(static_cast<uLong>(size));
    std::string compressed(compressed_size, '\0');
    if (compress2(reinterpret_cast<Bytef*>(compressed.data()), &compressed_size,
                  reinterpret_cast<const Bytef*>(bytes.data() + b * kBlock), static_cast<uLong>(size),
                  Z_DEFAULT_COMPRESSION) != Z_OK)
      throw std::runtime_error("WriteVtu: zlib compression failed");
    AppendBytes(header, static_cast<std::uint64_t>(compressed_size));
    data.append(compressed.data(), compressed_size);
  }
  return header + data;
}

// Writes the <DataArray> element; binary arrays go to `appended`.
void WriteArray(std::ostringstream& os, const VtkArray& a, VtkEncoding encoding, std::string& appended) {
  os << "        <DataArray " << a.attributes;
  if (encoding == VtkEncoding::kAscii) {
    os << " format=\"ascii\">\n" << a.ascii << "        </DataArray>\n";
    return;
  }
  os << " format=\"appended\" offset=\"" << appended.size() << "\"/>\n";
  appended += ZlibBlocks(a.bytes);
}

}  // namespace

void WriteVtu(const std::filesystem::path& file, const VtkUnstructuredGrid& grid, VtkEncoding encoding) {
  if (grid.cells.size() != grid.cell_types.size())
    throw std::logic_error("WriteVtu: one cell type per cell expected");
  std::string appended;
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" ";
  if (encoding == VtkEncoding::kAscii)
    os << "version=\"0.1\" byte_order=\"LittleEndian\">\n";
  else
    os << "version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\">\n";
  os << "  <UnstructuredGrid>\n"
     << "    <Piece NumberOfPoints=\"" << grid.points.rows() << "\" NumberOfCells=\"" << grid.cells.size() << "\">\n";
  os << "      <PointData>\n";
  for (const VtkField& f : grid.point_data) WriteArray(os, FieldArray(f, grid.points.rows(), "point"), encoding, appended);
  os << "      </PointData>\n      <CellData>\n";
  for (const VtkField& f : grid.cell_data)
    WriteArray(os, FieldArray(f, static_cast<Eigen::Index>(grid.cells.size()), "cell"), encoding, appended);
  os << "      </CellData>\n      <Points>\n";
  WriteArray(os, PointArray(grid.points), encoding, appended);
  os << "      </Points>\n      <Cells>\n";
  for (const VtkArray& a : CellArrays(grid)) WriteArray(os, a, encoding, appended);
  os << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n";
  if (encoding != VtkEncoding::kAscii) os << "  <AppendedData encoding=\"raw\">\n   _" << appended << "\n  </AppendedData>\n";
  os << "</VTKFile>\n";
  WriteFileAtomically(file, os.str());
}

void WritePvd(const std::filesystem::path& file, const std::vector<PvdEntry>& entries) {
  std::ostringstream os;
  os.precision(12);
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (const PvdEntry& e : entries)
    os << "    <DataSet timestep=\"" << e.time << "\" group=\"\" part=\"0\" file=\"" << e.vtu_file.string()
       << "\"/>\n";
  os << "  </Collection>\n</VTKFile>\n";
  WriteFileAtomically(file, os.str());
}

}  // namespace simchair
