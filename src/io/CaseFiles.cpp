#include "io/CaseFiles.hpp"

#include <SMP/Common/vtkSMPToolsAPI.h>  // vtkSMPTools.h does not compile as C++20 (VTK 9.1)
#include <unistd.h>
#include <vtkAOSDataArrayTemplate.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <array>
#include <cctype>
#include <charconv>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <type_traits>

#include "core/InputError.hpp"
#include "io/AtomicFile.hpp"
#include "io/TimeNames.hpp"

namespace pfem {

namespace fs = std::filesystem;

namespace {

// VTK's default SMP back end (TBB in Debian) spreads the small loops of the XML reader and
// writer over worker threads that then spin on sched_yield, on the cores the solver needs
// (strace shows thousands of sched_yield calls per run). Grids this small are
// read and written faster by one thread. Set once, before VTK's first parallel loop.
void useSequentialVtkLoops() {
  static const bool set = vtk::detail::smp::vtkSMPToolsAPI::GetInstance().SetBackend("Sequential");
  (void)set;
}

// Field data names that are not solverState entries.
const std::set<std::string> reservedFieldNames{"time", "timeIndex", "materialNames", "patchNames"};

// One 0/1 point array per node flag: the boundary flags are in every folder, for ParaView.
struct FlagArray {
  const char* name;
  std::uint8_t bit;
};
constexpr FlagArray flagArrays[] = {{"wall", NodeFlag::wall},
                                    {"freeSurface", NodeFlag::freeSurface},
                                    {"isolated", NodeFlag::isolated},
                                    {"interface", NodeFlag::interface}};
constexpr std::uint8_t knownFlagBits =
    NodeFlag::wall | NodeFlag::freeSurface | NodeFlag::isolated | NodeFlag::interface;

// VTK reports problems through events (printed on stderr when nobody listens); this
// collects them so that they become exceptions with the message in them.
class ErrorCollector {
 public:
  ErrorCollector() {
    command_->SetClientData(this);
    command_->SetCallback(&ErrorCollector::collect);
  }
  void watch(vtkObject* object) {
    object->AddObserver(vtkCommand::ErrorEvent, command_);
    object->AddObserver(vtkCommand::WarningEvent, command_);
  }
  vtkCommand* command() { return command_; }
  bool failed() const { return !messages_.empty(); }
  const std::string& messages() const { return messages_; }

 private:
  // VTK's text is "ERROR: In <source>, line N\n<class> (<address>): <message>\n...";
  // keep only <message>. The executive's "returned failure" follows every reader error
  // and adds nothing.
  static void collect(vtkObject* caller, unsigned long, void* clientData, void* callData) {
    auto* self = static_cast<ErrorCollector*>(clientData);
    std::string text = callData ? static_cast<const char*>(callData) : "unknown VTK error";
    if (vtkExecutive::SafeDownCast(caller) && !self->messages_.empty()) return;
    if (text.rfind("ERROR: In ", 0) == 0 || text.rfind("Warning: In ", 0) == 0)
      text.erase(0, text.find('\n') + 1);
    if (const auto address = text.find("): "); address != std::string::npos)
      text.erase(0, address + 3);
    text = text.substr(0, text.find('\n'));
    if (!self->messages_.empty()) self->messages_ += "; ";
    self->messages_ += text;
  }
  vtkNew<vtkCallbackCommand> command_;
  std::string messages_;
};

// VTK XML writes names as attributes; keep solverState keys to characters that need no
// escaping and that a user can type in ParaView's calculator.
bool isPlainName(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-'))
      return false;
  return true;
}

// How a field of Nodes (Nodes::forEachField) is stored as VTK point data: the array type,
// the components (vectors with z = 0: ParaView expects three), and the type's name.
template <class T>
struct VtkPointArray;
template <>
struct VtkPointArray<double> {
  using Array = vtkDoubleArray;
  using Scalar = double;
  static constexpr int components = 1;
  static constexpr const char* type = "Float64";
  static void put(Array& a, vtkIdType i, double v) { a.SetValue(i, v); }
  static double get(vtkAOSDataArrayTemplate<Scalar>& a, vtkIdType i) { return a.GetValue(i); }
};
template <>
struct VtkPointArray<Vector> {
  using Array = vtkDoubleArray;
  using Scalar = double;
  static constexpr int components = 3;
  static constexpr const char* type = "Float64";
  static void put(Array& a, vtkIdType i, const Vector& v) {
    const double xyz[3] = {v.x(), v.y(), 0.0};
    a.SetTypedTuple(i, xyz);
  }
  static Vector get(vtkAOSDataArrayTemplate<Scalar>& a, vtkIdType i) {
    return Vector(a.GetTypedComponent(i, 0), a.GetTypedComponent(i, 1));
  }
};
template <>
struct VtkPointArray<std::array<double, 3>> {
  using Array = vtkDoubleArray;
  using Scalar = double;
  static constexpr int components = 3;
  static constexpr const char* type = "Float64";
  static void put(Array& a, vtkIdType i, const std::array<double, 3>& v) {
    a.SetTypedTuple(i, v.data());
  }
  static std::array<double, 3> get(vtkAOSDataArrayTemplate<Scalar>& a, vtkIdType i) {
    return {a.GetTypedComponent(i, 0), a.GetTypedComponent(i, 1), a.GetTypedComponent(i, 2)};
  }
};
template <>
struct VtkPointArray<std::int64_t> {
  using Array = vtkTypeInt64Array;
  using Scalar = vtkTypeInt64;
  static constexpr int components = 1;
  static constexpr const char* type = "Int64";
  static void put(Array& a, vtkIdType i, std::int64_t v) { a.SetValue(i, v); }
  static std::int64_t get(vtkAOSDataArrayTemplate<Scalar>& a, vtkIdType i) { return a.GetValue(i); }
};
template <>
struct VtkPointArray<int> {
  using Array = vtkIntArray;
  using Scalar = int;
  static constexpr int components = 1;
  static constexpr const char* type = "Int32";
  static void put(Array& a, vtkIdType i, int v) { a.SetValue(i, v); }
  static int get(vtkAOSDataArrayTemplate<Scalar>& a, vtkIdType i) { return a.GetValue(i); }
};

template <>
struct VtkPointArray<std::uint8_t> {
  using Array = vtkUnsignedCharArray;
  using Scalar = unsigned char;
  static constexpr int components = 1;
  static constexpr const char* type = "UInt8";
  static void put(Array& a, vtkIdType i, std::uint8_t v) { a.SetValue(i, v); }
  static std::uint8_t get(vtkAOSDataArrayTemplate<Scalar>& a, vtkIdType i) { return a.GetValue(i); }
};

// The fields written as arrays of their own: not the positions (the VTK points) and not the
// flags (one 0/1 array per bit, flagArrays).
bool isPointArray(const char* fieldName) {
  const std::string_view name = fieldName;
  return !name.empty() && name != "flags";
}

template <class ArrayType>
vtkSmartPointer<ArrayType> namedArray(const char* name, int components, vtkIdType tuples) {
  auto array = vtkSmartPointer<ArrayType>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}

vtkSmartPointer<vtkStringArray> stringArray(const char* name,
                                            const std::vector<std::string>& values) {
  auto array = vtkSmartPointer<vtkStringArray>::New();
  array->SetName(name);
  array->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
    array->SetValue(static_cast<vtkIdType>(i), values[i]);
  return array;
}

vtkSmartPointer<vtkUnstructuredGrid> toGrid(const CaseState& state) {
  const Nodes& nodes = state.nodes;
  nodes.checkConsistent();
  const auto n = static_cast<vtkIdType>(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes.flags[i] & ~knownFlagBits)
      throw std::logic_error("writeTimeFolder: node " + std::to_string(i) +
                             " has a flag bit that the time folder format does not store");
  for (const auto& [key, value] : state.solverState)
    if (!isPlainName(key) || reservedFieldNames.count(key))
      throw std::invalid_argument("writeTimeFolder: solverState key '" + key +
                                  "' is reserved or not a plain name (letters, digits, _ . -)");

  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i) points->SetPoint(i, nodes.x[i].x(), nodes.x[i].y(), 0.0);
  grid->SetPoints(points);

  // Triangles first, then wall segments; the reader tells them apart by cell type.
  const auto cellCount = static_cast<vtkIdType>(state.triangles.size() + state.wallSegments.size());
  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(cellCount + 1);
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(
      static_cast<vtkIdType>(3 * state.triangles.size() + 2 * state.wallSegments.size()));
  vtkNew<vtkUnsignedCharArray> types;
  types->SetNumberOfValues(cellCount);
  vtkIdType cell = 0, entry = 0;
  auto addCell = [&](const int* ids, int count, unsigned char type) {
    offsets->SetValue(cell, entry);
    types->SetValue(cell++, type);
    for (int k = 0; k < count; ++k) {
      if (ids[k] < 0 || ids[k] >= n)
        throw std::logic_error("writeTimeFolder: a cell refers to node " + std::to_string(ids[k]) +
                               " of " + std::to_string(n));
      connectivity->SetValue(entry++, ids[k]);
    }
  };
  for (const Triangle& t : state.triangles) addCell(t.data(), 3, VTK_TRIANGLE);
  for (const Segment& s : state.wallSegments) addCell(s.data(), 2, VTK_LINE);
  offsets->SetValue(cell, entry);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  grid->SetCells(types, cells);

  // The fields of Nodes in the order Nodes::forEachField declares them; the history fields
  // in use after meshedX.
  vtkPointData* pointData = grid->GetPointData();
  auto addField = [&](const auto& field) {
    using Traits = VtkPointArray<typename std::decay_t<decltype(field)>::value_type>;
    const auto& values = nodes.*field.values;
    auto array = namedArray<typename Traits::Array>(field.name, Traits::components, n);
    for (vtkIdType i = 0; i < n; ++i) Traits::put(*array, i, values[i]);
    pointData->AddArray(array);
  };
  Nodes::forEachField([&](const auto& field) {
    if (!field.history && isPointArray(field.name)) addField(field);
  });
  for (const FlagArray& flag : flagArrays) {
    auto array = namedArray<vtkUnsignedCharArray>(flag.name, 1, n);
    for (vtkIdType i = 0; i < n; ++i) array->SetValue(i, (nodes.flags[i] & flag.bit) ? 1 : 0);
    pointData->AddArray(array);
  }
  if (!state.meshedPositions.empty()) {
    if (state.meshedPositions.size() != nodes.size())
      throw std::logic_error("writeTimeFolder: meshedPositions has " +
                             std::to_string(state.meshedPositions.size()) + " entries for " +
                             std::to_string(nodes.size()) + " nodes");
    auto meshed = namedArray<vtkDoubleArray>("meshedX", 3, n);
    for (vtkIdType i = 0; i < n; ++i) {
      const double x[3] = {state.meshedPositions[i].x(), state.meshedPositions[i].y(), 0.0};
      meshed->SetTypedTuple(i, x);
    }
    pointData->AddArray(meshed);
  }
  Nodes::forEachField([&](const auto& field) {
    if (field.history && !(nodes.*field.values).empty()) addField(field);
  });
  pointData->SetActiveScalars("p");
  pointData->SetActiveVectors("U");

  vtkFieldData* fieldData = grid->GetFieldData();
  auto time = namedArray<vtkDoubleArray>("time", 1, 1);
  time->SetValue(0, state.time);
  fieldData->AddArray(time);
  auto timeIndex = namedArray<vtkTypeInt64Array>("timeIndex", 1, 1);
  timeIndex->SetValue(0, state.timeIndex);
  fieldData->AddArray(timeIndex);
  fieldData->AddArray(stringArray("materialNames", nodes.materialNames));
  fieldData->AddArray(stringArray("patchNames", nodes.patchNames));
  for (const auto& [key, value] : state.solverState) {
    auto entry = namedArray<vtkDoubleArray>(key.c_str(), 1, 1);
    entry->SetValue(0, value);
    fieldData->AddArray(entry);
  }
  return grid;
}

void writeVtu(const fs::path& file, vtkUnstructuredGrid* grid) {
  ErrorCollector errors;  // declared first: it must outlive the VTK object it watches
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  errors.watch(writer);
  // Rendered in memory and written with one system call: to a file, VTK issues a write and
  // a seek for every small piece (thousands per time folder), which made the output a large
  // share of a small run.
  writer->WriteToOutputStringOn();
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->SetEncodeAppendedData(0);  // raw binary; VTK's default is base64
  writer->SetCompressorTypeToZLib();
  // Level 1: a file a little larger than at level 5, for clearly less output time.
  writer->SetCompressionLevel(1);
  writer->SetHeaderTypeToUInt64();  // UInt32 headers cap a block at 4 GiB
  writer->SetIdTypeToInt64();
  if (writer->Write() != 1 || errors.failed())
    throw std::runtime_error("cannot write " + file.string() + ": " +
                             (errors.failed() ? errors.messages() : "VTK writer failed"));
  const std::string bytes = writer->GetOutputString();
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.flush();
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

// The error for a file we could not make sense of.
InputError badFile(const fs::path& file, const std::string& what) {
  return InputError(SourceLocation{file.string(), 0, 0}, "", what);
}

std::string typeName(vtkAbstractArray* array) {
  return array ? std::string(array->GetDataTypeAsString()) + " with " +
                     std::to_string(array->GetNumberOfComponents()) + " component(s) and " +
                     std::to_string(array->GetNumberOfTuples()) + " tuple(s)"
               : std::string("missing");
}

// The named array as exactly the type it was written with, or an InputError.
template <class T>
vtkAOSDataArrayTemplate<T>* typedArray(const fs::path& file, vtkFieldData* data, const char* where,
                                       const char* name, int components, vtkIdType tuples,
                                       const char* expectedType) {
  vtkAbstractArray* array = data->GetAbstractArray(name);
  auto* typed = vtkArrayDownCast<vtkAOSDataArrayTemplate<T>>(array);
  if (!typed || typed->GetNumberOfComponents() != components ||
      typed->GetNumberOfTuples() != tuples)
    throw badFile(file, std::string(where) + " array '" + name + "' is " + typeName(array) +
                            "; expected " + expectedType + " with " + std::to_string(components) +
                            " component(s) and " + std::to_string(tuples) + " tuple(s)");
  return typed;
}

std::vector<std::string> readStrings(const fs::path& file, vtkFieldData* data, const char* name) {
  vtkAbstractArray* array = data->GetAbstractArray(name);
  auto* strings = vtkStringArray::SafeDownCast(array);
  if (!strings || strings->GetNumberOfComponents() != 1)
    throw badFile(file, std::string("field data array '") + name + "' is " + typeName(array) +
                            "; expected a string array");
  std::vector<std::string> values(static_cast<std::size_t>(strings->GetNumberOfValues()));
  for (vtkIdType i = 0; i < strings->GetNumberOfValues(); ++i)
    values[static_cast<std::size_t>(i)] = strings->GetValue(i);
  return values;
}

CaseState fromGrid(const fs::path& file, vtkUnstructuredGrid* grid) {
  CaseState state;
  Nodes& nodes = state.nodes;
  const vtkIdType n = grid->GetNumberOfPoints();
  vtkPoints* points = grid->GetPoints();
  if (n > 0 && (!points || points->GetDataType() != VTK_DOUBLE))
    throw badFile(file, "points are not Float64");

  // Each field of Nodes as Nodes::forEachField declares it; a history field only when the
  // folder has it.
  vtkPointData* pointData = grid->GetPointData();
  const auto count = static_cast<std::size_t>(n);
  nodes.resize(count, false);
  Nodes::forEachField([&](const auto& field) {
    if (!isPointArray(field.name)) return;
    if (field.history && !pointData->GetAbstractArray(field.name)) return;
    using Traits = VtkPointArray<typename std::decay_t<decltype(field)>::value_type>;
    auto* array = typedArray<typename Traits::Scalar>(file, pointData, "point", field.name,
                                                      Traits::components, n, Traits::type);
    auto& values = nodes.*field.values;
    values.resize(count);
    for (vtkIdType i = 0; i < n; ++i) values[static_cast<std::size_t>(i)] = Traits::get(*array, i);
  });
  std::vector<vtkAOSDataArrayTemplate<unsigned char>*> flags;
  for (const FlagArray& flag : flagArrays)
    flags.push_back(typedArray<unsigned char>(file, pointData, "point", flag.name, 1, n, "UInt8"));

  vtkAOSDataArrayTemplate<double>* meshed = nullptr;
  if (pointData->GetAbstractArray("meshedX"))
    meshed = typedArray<double>(file, pointData, "point", "meshedX", 3, n, "Float64");

  if (meshed) {
    state.meshedPositions.resize(count);
    for (vtkIdType i = 0; i < n; ++i)
      state.meshedPositions[static_cast<std::size_t>(i)] =
          Vector(meshed->GetTypedComponent(i, 0), meshed->GetTypedComponent(i, 1));
  }
  for (vtkIdType i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    double position[3];
    points->GetPoint(i, position);
    nodes.x[k] = Vector(position[0], position[1]);
    std::uint8_t bits = 0;
    for (std::size_t f = 0; f < flags.size(); ++f) {
      const unsigned char value = flags[f]->GetValue(i);
      if (value > 1)
        throw badFile(file, std::string("point array '") + flagArrays[f].name + "' holds " +
                                std::to_string(value) + " at point " + std::to_string(i) +
                                "; expected 0 or 1");
      if (value) bits |= flagArrays[f].bit;
    }
    nodes.flags[k] = bits;
  }

  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
    vtkIdType size = 0;
    const vtkIdType* ids = nullptr;
    grid->GetCellPoints(c, size, ids);
    const int type = grid->GetCellType(c);
    if (!((type == VTK_TRIANGLE && size == 3) || (type == VTK_LINE && size == 2)))
      throw badFile(file, "cell " + std::to_string(c) + " has VTK type " + std::to_string(type) +
                              " with " + std::to_string(size) +
                              " points; expected triangles (5) and lines (3)");
    for (vtkIdType k = 0; k < size; ++k)
      if (ids[k] < 0 || ids[k] >= n)
        throw badFile(file, "cell " + std::to_string(c) + " refers to point " +
                                std::to_string(ids[k]) + " of " + std::to_string(n));
    if (type == VTK_TRIANGLE)
      state.triangles.push_back(
          {static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2])});
    else
      state.wallSegments.push_back({static_cast<int>(ids[0]), static_cast<int>(ids[1])});
  }

  vtkFieldData* fieldData = grid->GetFieldData();
  state.time =
      typedArray<double>(file, fieldData, "field data", "time", 1, 1, "Float64")->GetValue(0);
  state.timeIndex =
      typedArray<vtkTypeInt64>(file, fieldData, "field data", "timeIndex", 1, 1, "Int64")
          ->GetValue(0);
  nodes.materialNames = readStrings(file, fieldData, "materialNames");
  nodes.patchNames = readStrings(file, fieldData, "patchNames");
  for (int a = 0; a < fieldData->GetNumberOfArrays(); ++a) {
    vtkAbstractArray* array = fieldData->GetAbstractArray(a);
    const char* name = array ? array->GetName() : nullptr;
    if (!name || reservedFieldNames.count(name)) continue;
    state.solverState[name] =
        typedArray<double>(file, fieldData, "field data", name, 1, 1, "Float64")->GetValue(0);
  }
  return state;
}

// Removes a folder we created, without throwing (used while another error propagates).
void removeQuietly(const fs::path& path) {
  std::error_code ignored;
  fs::remove_all(path, ignored);
}

std::string hiddenName(const std::string& name, const char* purpose) {
  return "." + name + "." + purpose + "-" + std::to_string(::getpid());
}

}  // namespace

fs::path writeTimeFolder(const fs::path& caseDir, const std::string& timeName,
                         const CaseState& state, bool overwrite) {
  if (!parseTimeName(timeName))
    throw std::invalid_argument("writeTimeFolder: '" + timeName + "' is not a time name");
  if (!fs::is_directory(caseDir))
    throw InputError("case folder '" + caseDir.string() + "' does not exist");
  const fs::path target = caseDir / timeName;
  auto refuseExisting = [&] {
    throw std::runtime_error("time folder '" + target.string() +
                             "' exists already; not overwriting it (use -overwrite)");
  };
  // Checked before the (possibly long) write, and again before the rename.
  if (!overwrite && fs::exists(target)) refuseExisting();

  useSequentialVtkLoops();
  const vtkSmartPointer<vtkUnstructuredGrid> grid = toGrid(state);
  const fs::path temporary = caseDir / hiddenName(timeName, "tmp");
  removeQuietly(temporary);
  try {
    fs::create_directory(temporary);
    writeVtu(temporary / timeFolderFileName, grid);
    if (!fs::exists(target)) {
      fs::rename(temporary, target);
    } else {
      if (!overwrite) refuseExisting();
      // rename() cannot replace a non-empty folder: move the old one aside first, and put
      // it back if the new one cannot go in, so that the case never lacks the folder.
      const fs::path old = caseDir / hiddenName(timeName, "old");
      removeQuietly(old);
      fs::rename(target, old);
      try {
        fs::rename(temporary, target);
      } catch (...) {
        std::error_code ignored;
        fs::rename(old, target, ignored);
        throw;
      }
      fs::remove_all(old);
    }
  } catch (...) {
    removeQuietly(temporary);
    throw;
  }
  return target;
}

CaseState readTimeFolder(const fs::path& timeFolder) {
  useSequentialVtkLoops();
  if (!fs::is_directory(timeFolder))
    throw InputError("time folder '" + timeFolder.string() + "' does not exist");
  const fs::path file = timeFolder / timeFolderFileName;
  if (!fs::is_regular_file(file))
    throw InputError("time folder '" + timeFolder.string() + "' has no " + timeFolderFileName);

  ErrorCollector errors;  // declared first: it must outlive the VTK object it watches
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  errors.watch(reader);
  reader->SetParserErrorObserver(errors.command());
  reader->SetReaderErrorObserver(errors.command());
  if (!reader->CanReadFile(file.c_str()))
    throw badFile(file, "not a VTK XML unstructured grid (.vtu) file");
  reader->SetFileName(file.c_str());
  errors.watch(reader->GetExecutive());
  try {
    reader->Update();
  } catch (const std::exception& error) {
    // Damaged block headers can make VTK ask for absurd allocations.
    throw badFile(file, std::string("damaged data (") + error.what() + ")");
  }
  vtkUnstructuredGrid* grid = reader->GetOutput();
  if (errors.failed() || !grid)
    throw badFile(file,
                  "unreadable: " + (errors.failed() ? errors.messages() : std::string("no data")));
  return fromGrid(file, grid);
}

fs::path writePvd(const fs::path& caseDir) {
  fs::path absoluteCase = fs::absolute(caseDir).lexically_normal();
  if (!absoluteCase.has_filename()) absoluteCase = absoluteCase.parent_path();
  const std::string caseName = absoluteCase.filename().string();
  const fs::path pvd = caseDir / (caseName + ".pvd");

  std::ostringstream text;
  text << "<?xml version=\"1.0\"?>\n"
       << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
       << "  <Collection>\n";
  for (const TimeFolder& folder : listTimeFolders(caseDir)) {
    if (!fs::is_regular_file(folder.path / timeFolderFileName)) continue;
    // The shortest text that reads back as the same double: as exact as %.17g, but
    // 0.05 stays "0.05" instead of "0.050000000000000003".
    char timestep[32];
    const auto written = std::to_chars(timestep, timestep + sizeof timestep, folder.value);
    text << "    <DataSet timestep=\"" << std::string_view(timestep, written.ptr)
         << "\" group=\"\" part=\"0\" file=\"" << folder.name << '/' << timeFolderFileName
         << "\"/>\n";
  }
  text << "  </Collection>\n"
       << "</VTKFile>\n";

  writeFileAtomically(pvd, text.str());
  return pvd;
}

}  // namespace pfem
