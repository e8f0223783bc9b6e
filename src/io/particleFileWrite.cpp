// Writing particles.vtp (doc/design.md section 3.4): the particle record as VTK PolyData, one
// vertex per particle, written by the one poly-data writer (polyDataWriter.h).
#include <fmt/format.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnsignedCharArray.h>

#include <cstring>

#include "core/dictionary.h"
#include "core/errors.h"
#include "io/particleFile.h"
#include "io/particlePolyData.h"
#include "io/polyDataWriter.h"

namespace sph::io {

namespace {

std::string writeError(const std::filesystem::path& file, const std::string& reason) {
  return fmt::format("cannot write '{}': {}", file.string(), reason);
}

template <class Array>
vtkSmartPointer<Array> namedArray(const char* name, int components, vtkIdType tuples) {
  auto array = vtkSmartPointer<Array>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(tuples);
  return array;
}

vtkSmartPointer<vtkDoubleArray> vectorArray(const char* name, const std::vector<Vec3>& values) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double));  // a vector of Vec3 is a packed double array
  auto array = namedArray<vtkDoubleArray>(name, 3, static_cast<vtkIdType>(values.size()));
  if (!values.empty())
    std::memcpy(array->GetPointer(0), values.data(), values.size() * sizeof(Vec3));
  return array;
}

template <class Array, class T>
vtkSmartPointer<Array> scalarArray(const char* name, const std::vector<T>& values) {
  static_assert(sizeof(typename Array::ValueType) == sizeof(T));
  auto array = namedArray<Array>(name, 1, static_cast<vtkIdType>(values.size()));
  if (!values.empty()) std::memcpy(array->GetPointer(0), values.data(), values.size() * sizeof(T));
  return array;
}

vtkSmartPointer<vtkDoubleArray> fieldDouble(const char* name, double value) {
  auto array = namedArray<vtkDoubleArray>(name, 1, 1);
  array->SetValue(0, value);
  return array;
}

vtkSmartPointer<vtkDoubleArray> fieldVector(const char* name, const Vec3& value) {
  auto array = namedArray<vtkDoubleArray>(name, 3, 1);
  array->SetTypedTuple(0, value.data());
  return array;
}

void checkSizes(const std::filesystem::path& file, const ParticleFileData& data) {
  const std::size_t n = data.size();
  auto check = [&](const char* name, std::size_t size) {
    if (size != n)
      throw InputError(
          writeError(file, fmt::format("'{}' has {} values for {} particles", name, size, n)));
  };
  check("velocity", data.velocity.size());
  check("density", data.density.size());
  check("pressure", data.pressure.size());
  check("mass", data.mass.size());
  check("kind", data.kind.size());
  check("body", data.body.size());
  check("id", data.id.size());
  if (!data.referencePosition.empty()) check("referencePosition", data.referencePosition.size());
  if (!data.ghostOffset.empty()) check("ghostOffset", data.ghostOffset.size());
}

}  // namespace

vtkSmartPointer<vtkPolyData> particlePolyData(const std::filesystem::path& file,
                                              const ParticleFileData& data) {
  checkSizes(file, data);

  const auto n = static_cast<vtkIdType>(data.size());
  vtkNew<vtkPolyData> polyData;

  vtkNew<vtkPoints> points;
  points->SetData(vectorArray("Points", data.position));
  polyData->SetPoints(points);

  // One vertex cell per particle, so that ParaView shows points without a glyph filter.
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  for (vtkIdType i = 0; i < n; ++i) {
    offsets->SetValue(i, i);
    connectivity->SetValue(i, i);
  }
  offsets->SetValue(n, n);
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, connectivity);
  polyData->SetVerts(verts);

  vtkPointData* pointData = polyData->GetPointData();
  pointData->AddArray(vectorArray("velocity", data.velocity));
  pointData->AddArray(scalarArray<vtkDoubleArray>("density", data.density));
  pointData->AddArray(scalarArray<vtkDoubleArray>("pressure", data.pressure));
  pointData->AddArray(scalarArray<vtkDoubleArray>("mass", data.mass));
  pointData->AddArray(scalarArray<vtkUnsignedCharArray>("kind", data.kind));
  pointData->AddArray(scalarArray<vtkIntArray>("body", data.body));
  pointData->AddArray(scalarArray<vtkTypeInt64Array>("id", data.id));
  if (!data.referencePosition.empty())
    pointData->AddArray(vectorArray("referencePosition", data.referencePosition));
  if (!data.ghostOffset.empty()) pointData->AddArray(vectorArray("ghostOffset", data.ghostOffset));

  vtkFieldData* fieldData = polyData->GetFieldData();
  fieldData->AddArray(fieldDouble("TimeValue", data.time));
  auto dimension = namedArray<vtkIntArray>("dimension", 1, 1);
  dimension->SetValue(0, data.dimension);
  fieldData->AddArray(dimension);
  fieldData->AddArray(fieldDouble("dx", data.dx));
  fieldData->AddArray(fieldVector("domainMin", data.domainMin));
  fieldData->AddArray(fieldVector("domainMax", data.domainMax));
  const auto flagArray = [](const char* name, const auto& flags) {
    auto array = namedArray<vtkIntArray>(name, static_cast<int>(flags.size()), 1);
    for (std::size_t c = 0; c < flags.size(); ++c)
      array->SetValue(static_cast<vtkIdType>(c), flags[c]);
    return array;
  };
  fieldData->AddArray(flagArray("periodic", data.periodic));
  fieldData->AddArray(flagArray("outflow", data.outflow));
  fieldData->AddArray(fieldDouble("referenceDepth", data.referenceDepth));
  fieldData->AddArray(fieldDouble("bedLevel", data.bedLevel));
  for (std::size_t i = 0; i < data.bodyNames.size(); ++i)
    if (data.bodyNames[i].find('\0') != std::string::npos)
      throw InputError(writeError(file, fmt::format("body name {} contains a NUL character", i)));
  vtkNew<vtkStringArray> bodyNames;
  bodyNames->SetName("bodyNames");
  bodyNames->SetNumberOfValues(static_cast<vtkIdType>(data.bodyNames.size()));
  for (std::size_t i = 0; i < data.bodyNames.size(); ++i)
    bodyNames->SetValue(static_cast<vtkIdType>(i), data.bodyNames[i]);
  fieldData->AddArray(bodyNames);
  if (data.subdomain >= 0) {
    auto subdomain = namedArray<vtkIntArray>("subdomain", 1, 1);
    subdomain->SetValue(0, data.subdomain);
    fieldData->AddArray(subdomain);
    auto boxes = namedArray<vtkDoubleArray>("subdomainBoxes", 6,
                                            static_cast<vtkIdType>(data.subdomainBoxes.size()));
    for (std::size_t b = 0; b < data.subdomainBoxes.size(); ++b)
      for (int c = 0; c < 6; ++c)
        boxes->SetComponent(static_cast<vtkIdType>(b), c, data.subdomainBoxes[b][c]);
    fieldData->AddArray(boxes);
  }
  return polyData;
}

void writeParticles(const std::filesystem::path& file, const ParticleFileData& data,
                    const WriteOptions& options) {
  const vtkSmartPointer<vtkPolyData> polyData = particlePolyData(file, data);
  PolyDataFormat format;
  format.encoding = options.binary ? PolyDataEncoding::appended : PolyDataEncoding::ascii;
  format.compressed = options.compressed;
  writePolyData(file, polyData, format);
}

WriteOptions readWriteOptions(const Dictionary& controlDict) {
  WriteOptions options;
  options.binary = controlDict.word("writeFormat", "binary", {"binary", "ascii"}) == "binary";
  options.compressed = controlDict.boolean("writeCompression", false);
  return options;
}

}  // namespace sph::io
