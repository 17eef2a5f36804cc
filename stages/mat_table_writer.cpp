#include "stages/mat_table_writer.h"

#include <matio.h>
#include <unistd.h>

#include <cctype>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "core/column_unit.h"
#include "core/error.h"

namespace simchair {
namespace {

namespace fs = std::filesystem;

// MATLAB's namelengthmax.
constexpr std::size_t kMaxNameLength = 63;

struct MatFileCloser {
  void operator()(mat_t* mat) const { Mat_Close(mat); }
};

matvar_t* CharVariable(const std::string& name, const std::string& text) {
  std::size_t dims[2] = {1, text.size()};
  // MAT_F_DONT_COPY_DATA is not used: matio copies the text, so the strings
  // may go out of scope before the write.
  return Mat_VarCreate(name.c_str(), MAT_C_CHAR, MAT_T_UTF8, 2, dims, const_cast<char*>(text.data()), 0);
}

// A struct of char fields, written as one variable.
void WriteCharStruct(mat_t* mat, const fs::path& file, const std::string& name,
                     std::vector<std::pair<std::string, std::string>> fields) {
  std::set<std::string> seen;  // a field name twice (a metadata key that is also a fixed one): "_2", ...
  for (auto& [field, value] : fields) {
    const std::string base = field;
    for (int n = 2; !seen.insert(field).second; ++n) field = base + "_" + std::to_string(n);
  }
  std::vector<const char*> names;
  for (const auto& [field, value] : fields) names.push_back(field.c_str());
  std::size_t dims[2] = {1, 1};
  matvar_t* s = Mat_VarCreateStruct(name.c_str(), 2, dims, names.data(), static_cast<unsigned>(names.size()));
  if (s == nullptr) throw InputError(file.string() + ": cannot create the MAT struct " + name);
  for (const auto& [field, value] : fields) Mat_VarSetStructFieldByName(s, field.c_str(), 0, CharVariable(field, value));
  const int status = Mat_VarWrite(mat, s, MAT_COMPRESSION_ZLIB);
  Mat_VarFree(s);
  if (status != 0) throw InputError(file.string() + ": cannot write the MAT struct " + name);
}

// `simchair run` writes its passages on threads: matio makes no promise of
// thread safety (Debian's HDF5 under it is built thread-safe), so one file
// at a time; a file takes milliseconds.
std::mutex& MatioMutex() {
  static std::mutex matio;
  return matio;
}

struct MatVarFree {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using MatVar = std::unique_ptr<matvar_t, MatVarFree>;

// The text of a char field of a struct variable ("" when absent).
std::string CharField(matvar_t* s, const std::string& field) {
  matvar_t* f = s == nullptr ? nullptr : Mat_VarGetStructFieldByName(s, field.c_str(), 0);
  if (f == nullptr || f->class_type != MAT_C_CHAR || f->data == nullptr) return "";
  return std::string(static_cast<const char*>(f->data), f->nbytes);
}

}  // namespace

SpringTable ReadMatTable(const fs::path& file) {
  const std::lock_guard<std::mutex> lock(MatioMutex());
  const std::unique_ptr<mat_t, MatFileCloser> mat(Mat_Open(file.c_str(), MAT_ACC_RDONLY));
  if (!mat) throw InputError(file.string() + ": not a MAT file matio can read (expected `--timeseries-format mat`)");
  std::vector<std::string> names;
  while (const MatVar info{Mat_VarReadNextInfo(mat.get())})
    if (info->class_type == MAT_C_DOUBLE && info->rank == 2 && info->dims[1] == 1 && info->name != nullptr)
      names.emplace_back(info->name);
  const MatVar metadata{Mat_VarRead(mat.get(), "metadata")};
  SpringTable table;
  table.metadata.input_hash = CharField(metadata.get(), "input_hash");
  std::vector<std::vector<double>> columns;
  for (const std::string& name : names) {
    const MatVar v{Mat_VarRead(mat.get(), name.c_str())};
    if (!v || v->data == nullptr) throw InputError(file.string() + ": cannot read the MAT variable " + name);
    const double* data = static_cast<const double*>(v->data);
    columns.emplace_back(data, data + v->dims[0]);
    if (columns.back().size() != columns.front().size())
      throw InputError(file.string() + ": the MAT variable " + name + " has " + std::to_string(v->dims[0]) +
                       " rows, " + names.front() + " " + std::to_string(columns.front().size()));
    const std::string original = CharField(metadata.get(), MatVariableName("column_" + name));
    table.columns.push_back(original.empty() ? name : original);
  }
  if (columns.empty()) throw InputError(file.string() + ": no double column vector in the MAT file");
  table.values.resize(static_cast<Eigen::Index>(columns.front().size()), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t c = 0; c < columns.size(); ++c)
    for (std::size_t r = 0; r < columns[c].size(); ++r)
      table.values(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = columns[c][r];
  return table;
}

std::string MatVariableName(const std::string& column_name) {
  std::string name;
  for (const char c : column_name) name += std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_';
  if (name.empty() || !std::isalpha(static_cast<unsigned char>(name.front()))) name = "v_" + name;
  if (name.size() > kMaxNameLength) name.resize(kMaxNameLength);
  return name;
}

void WriteMatTable(const fs::path& file, const SpringTable& table) {
  std::error_code ec;
  if (file.has_parent_path()) {
    fs::create_directories(file.parent_path(), ec);
    if (ec) throw InputError(file.parent_path().string() + ": cannot create directory: " + ec.message());
  }
  const fs::path temporary = file.string() + ".tmp." + std::to_string(static_cast<long>(::getpid()));
  fs::remove(temporary, ec);
  std::vector<std::pair<std::string, std::string>> units, metadata = {
      {"producer", table.metadata.producer}, {"version", table.metadata.version},
      {"input_hash", table.metadata.input_hash}, {"rows", std::to_string(table.values.rows())}};
  for (const auto& [key, value] : table.metadata.entries) metadata.emplace_back(MatVariableName(key), value);
  const std::lock_guard<std::mutex> lock(MatioMutex());
  try {
    const std::unique_ptr<mat_t, MatFileCloser> mat(
        Mat_CreateVer(temporary.c_str(), "MATLAB 7.3 MAT-file, written by simchair", MAT_FT_MAT73));
    if (!mat) throw InputError(temporary.string() + ": cannot create the MAT file (MAT 7.3 needs matio with HDF5)");
    std::set<std::string> taken = {"units", "metadata"};
    const Eigen::Index rows = table.values.rows();
    std::vector<double> column(static_cast<std::size_t>(rows));
    for (std::size_t c = 0; c < table.columns.size(); ++c) {
      const std::string& original = table.columns[c];
      const std::string name = MatVariableName(original);
      if (!taken.insert(name).second)
        throw InputError(file.string() + ": column " + original + " gives the MAT variable " + name +
                         " a second time");
      if (name != original) metadata.emplace_back(MatVariableName("column_" + name), original);
      units.emplace_back(name, UnitOfColumn(original));
      for (Eigen::Index r = 0; r < rows; ++r) column[static_cast<std::size_t>(r)] = table.values(r, static_cast<Eigen::Index>(c));
      std::size_t dims[2] = {static_cast<std::size_t>(rows), 1};
      matvar_t* v = Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, column.data(), MAT_F_DONT_COPY_DATA);
      if (v == nullptr) throw InputError(file.string() + ": cannot create the MAT variable " + name);
      const int status = Mat_VarWrite(mat.get(), v, MAT_COMPRESSION_ZLIB);
      Mat_VarFree(v);
      if (status != 0) throw InputError(temporary.string() + ": cannot write the MAT variable " + name + " (disk full?)");
    }
    WriteCharStruct(mat.get(), temporary, "units", units);
    WriteCharStruct(mat.get(), temporary, "metadata", metadata);
  } catch (...) {
    fs::remove(temporary, ec);
    throw;
  }
  fs::rename(temporary, file, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw InputError(file.string() + ": cannot rename temporary file into place");
  }
}

}  // namespace simchair
