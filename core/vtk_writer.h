// VTK XML unstructured-grid (.vtu) and ParaView collection (.pvd) output, so
// deformed FE models open in ParaView (written atomically). By default the
// arrays are zlib-compressed binary in the file's appended section (VTK's
// vtkZLibDataCompressor layout): a third of the ASCII size or less, points
// bit-exact; ASCII stays available for reading a file by eye.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace simchair {

// VTK cell type ids used here.
enum class VtkCellType : int { kLine = 3, kTriangle = 5, kQuadraticTriangle = 22, kQuadraticWedge = 26 };

// How a field's values are stored in the binary encoding (ASCII is always
// the shortest round-trip text of the double).
enum class VtkPrecision {
  kFloat64,
  kFloat32,  // relative rounding 6e-8: enough for a picture, half the bytes
};

struct VtkField {
  std::string name;              // with unit, e.g. "von_Mises_Pa", "displacement_m"
  Eigen::MatrixXd values;        // one row per point (or cell); 1 or 3 columns
  VtkPrecision precision = VtkPrecision::kFloat64;
};

struct VtkUnstructuredGrid {
  Eigen::MatrixX3d points;                       // one row per point (2-D models: z = 0)
  std::vector<std::vector<int>> cells;           // point indices in VTK order
  std::vector<VtkCellType> cell_types;           // one per cell
  std::vector<VtkField> point_data;
  std::vector<VtkField> cell_data;
};

enum class VtkEncoding {
  kZlibBinary,  // appended raw section, each array zlib-compressed in 32 KiB blocks, UInt64 headers
  kAscii,       // every number as the shortest text that reads back as the same double
};

void WriteVtu(const std::filesystem::path& file, const VtkUnstructuredGrid& grid,
              VtkEncoding encoding = VtkEncoding::kZlibBinary);

struct PvdEntry {
  double time;                                   // load parameter or time
  std::filesystem::path vtu_file;                // relative to the .pvd file
};
void WritePvd(const std::filesystem::path& file, const std::vector<PvdEntry>& entries);

}  // namespace simchair
