#include "core/vtk_writer.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"

namespace simchair {
namespace {

// The shortest text that reads back as the same double (to_chars: several
// times faster than a stream's printf path, and exact).
void WriteNumber(std::ostringstream& os, double v) {
  char buffer[32];
  os.write(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr - buffer);
}

void WriteArray(std::ostringstream& os, const VtkField& field, Eigen::Index expected_rows, const char* where) {
  if (field.values.rows() != expected_rows)
    throw std::logic_error(std::string("WriteVtu: ") + where + " field '" + field.name + "' has " +
                           std::to_string(field.values.rows()) + " rows, expected " + std::to_string(expected_rows));
  const Eigen::Index components = field.values.cols();
  os << "        <DataArray type=\"Float64\" Name=\"" << field.name << "\" NumberOfComponents=\"" << components
     << "\" format=\"ascii\">\n";
  for (Eigen::Index r = 0; r < field.values.rows(); ++r) {
    os << "         ";
    for (Eigen::Index c = 0; c < components; ++c) {
      const double v = field.values(r, c);
      os << ' ';
      WriteNumber(os, std::isfinite(v) ? v : 0.0);
    }
    os << "\n";
  }
  os << "        </DataArray>\n";
}

}  // namespace

void WriteVtu(const std::filesystem::path& file, const VtkUnstructuredGrid& grid) {
  if (grid.cells.size() != grid.cell_types.size())
    throw std::logic_error("WriteVtu: one cell type per cell expected");
  std::ostringstream os;
  os.precision(12);
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
     << "  <UnstructuredGrid>\n"
     << "    <Piece NumberOfPoints=\"" << grid.points.rows() << "\" NumberOfCells=\"" << grid.cells.size() << "\">\n";
  os << "      <PointData>\n";
  for (const VtkField& f : grid.point_data) WriteArray(os, f, grid.points.rows(), "point");
  os << "      </PointData>\n      <CellData>\n";
  for (const VtkField& f : grid.cell_data) WriteArray(os, f, static_cast<Eigen::Index>(grid.cells.size()), "cell");
  os << "      </CellData>\n      <Points>\n"
     << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (Eigen::Index r = 0; r < grid.points.rows(); ++r) {
    os << "         ";
    for (Eigen::Index c = 0; c < 3; ++c) {
      os << ' ';
      WriteNumber(os, grid.points(r, c));
    }
    os << "\n";
  }
  os << "        </DataArray>\n      </Points>\n      <Cells>\n"
     << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& cell : grid.cells) {
    os << "         ";
    for (int p : cell) {
      if (p < 0 || p >= grid.points.rows()) throw std::logic_error("WriteVtu: cell refers to a missing point");
      os << ' ' << p;
    }
    os << "\n";
  }
  os << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n         ";
  std::size_t offset = 0;
  for (const auto& cell : grid.cells) os << ' ' << (offset += cell.size());
  os << "\n        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n         ";
  for (VtkCellType t : grid.cell_types) os << ' ' << static_cast<int>(t);
  os << "\n        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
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
