// Reading back the .vtu files that core/vtk_writer.h writes (zlib-compressed
// appended binary or ASCII; Int32 connectivity, UInt8 types, Float32/Float64
// fields) and the .pvd collections' entries, so that a later stage or the
// report can draw a state the FE stage wrote (the 3-D insert segment at the
// paper's phi = -7.4 deg, pipeline/report.cpp). Not a general VTK reader:
// what it does not know (another header type, compressor or array type) is a
// clear error naming the file.
#pragma once

#include <filesystem>
#include <vector>

#include "core/vtk_writer.h"

namespace simchair {

// Throws InputError (file, what is wrong) on a file it cannot read.
VtkUnstructuredGrid ReadVtu(const std::filesystem::path& file);

// The DataSet entries of a .pvd (time and file relative to the .pvd), in file order.
std::vector<PvdEntry> ReadPvd(const std::filesystem::path& file);

}  // namespace simchair
