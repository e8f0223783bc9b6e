// Reading particles.vtp (doc/design.md sections 3.4 and 8.2): the structure check, then VTK's
// reader, then every value checked before use.
#include <fmt/format.h>
#include <vtkAbstractArray.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkType.h>
#include <vtkXMLPolyDataReader.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <type_traits>
#include <unordered_set>
#include <utility>

#include "core/errors.h"
#include "io/particleFile.h"
#include "io/particleFileCheck.h"
#include "io/vtkMessages.h"

namespace sph::io {

namespace {

class ParticleFileReader {
 public:
  ParticleFileReader(const std::filesystem::path& file, vtkPolyData* polyData)
      : file_(file), polyData_(polyData), n_(polyData->GetNumberOfPoints()) {}

  ParticleFileData read() {
    ParticleFileData data;
    readIds(data.id);
    readPositions(data.position, data.id);
    readVector("velocity", data.velocity, data.id);
    readScalar("density", data.density, data.id, true);
    readScalar("pressure", data.pressure, data.id);
    readScalar("mass", data.mass, data.id, true);
    readInteger("kind", data.kind, data.id);
    for (std::size_t i = 0; i < data.kind.size(); ++i)
      if (data.kind[i] > 2)
        throw InputError(readError(
            file_, fmt::format("'kind' of particle id {} is {}, expected 0 (fluid), 1 (fixed "
                               "boundary) or 2 (moving boundary)",
                               data.id[i], data.kind[i])));
    readInteger("body", data.body, data.id);
    if (hasPointArray("referencePosition"))
      readVector("referencePosition", data.referencePosition, data.id);
    if (hasPointArray("ghostOffset")) readVector("ghostOffset", data.ghostOffset, data.id);
    readFieldData(data);
    return data;
  }

 private:
  bool hasPointArray(const char* name) const {
    vtkPointData* pointData = polyData_->GetPointData();
    return pointData && pointData->GetAbstractArray(name) != nullptr;
  }

  vtkDataArray* pointArray(const char* name, int components) const {
    vtkPointData* pointData = polyData_->GetPointData();
    vtkAbstractArray* abstract = pointData ? pointData->GetAbstractArray(name) : nullptr;
    if (abstract == nullptr)
      throw InputError(readError(file_, fmt::format("point array '{}' missing", name)));
    auto* array = vtkDataArray::SafeDownCast(abstract);
    if (array == nullptr)
      throw InputError(readError(file_, fmt::format("point array '{}' is not numeric", name)));
    if (array->GetNumberOfComponents() != components)
      throw InputError(
          readError(file_, fmt::format("point array '{}' has {} components, expected {}", name,
                                       array->GetNumberOfComponents(), components)));
    if (array->GetNumberOfTuples() != n_)
      throw InputError(readError(file_, fmt::format("point array '{}' has {} tuples for {} points",
                                                    name, array->GetNumberOfTuples(), n_)));
    return array;
  }

  // Integral values, read exactly whatever the stored type (GetComponent would round 64-bit
  // integers through double).
  template <class T>
  void readIntegralValues(vtkDataArray* array, const char* name, std::vector<T>& out,
                          const std::vector<std::int64_t>* ids) const {
    out.resize(static_cast<std::size_t>(n_));
    auto fail = [&](vtkIdType i, const std::string& value) {
      std::string who =
          ids ? fmt::format("particle id {}", (*ids)[i]) : fmt::format("particle {} (0-based)", i);
      throw InputError(readError(
          file_, fmt::format("'{}' of {} is {}, expected an integer in [{}, {}]", name, who, value,
                             std::numeric_limits<T>::min(), std::numeric_limits<T>::max())));
    };
    auto copy = [&](const auto* values) {
      using Stored = std::remove_cvref_t<decltype(*values)>;
      for (vtkIdType i = 0; i < n_; ++i) {
        const Stored v = values[i];
        if constexpr (std::is_floating_point_v<Stored>) {
          // Doubles hold every integer up to 2^53 exactly; the range test uses 2^63 etc.
          const double lo = static_cast<double>(std::numeric_limits<T>::min());
          const double hi = std::ldexp(1.0, std::numeric_limits<T>::digits);  // exclusive
          if (!std::isfinite(v) || v != std::trunc(v) || v < lo || v >= hi)
            fail(i, fmt::format("{}", v));
          out[static_cast<std::size_t>(i)] = static_cast<T>(v);
        } else {
          // Widen first: std::in_range does not accept char.
          using Wide = std::conditional_t<std::is_signed_v<Stored>, long long, unsigned long long>;
          const Wide w = v;
          if (!std::in_range<T>(w)) fail(i, fmt::format("{}", w));
          out[static_cast<std::size_t>(i)] = static_cast<T>(v);
        }
      }
    };
    if (n_ == 0) return;
    switch (array->GetDataType()) {
      vtkTemplateMacro(copy(static_cast<const VTK_TT*>(array->GetVoidPointer(0))));
      default:
        throw InputError(readError(file_, fmt::format("point array '{}' has unsupported type {}",
                                                      name, array->GetDataTypeAsString())));
    }
  }

  void readIds(std::vector<std::int64_t>& ids) const {
    vtkDataArray* array = pointArray("id", 1);
    readIntegralValues(array, "id", ids, nullptr);
    std::unordered_set<std::int64_t> seen;
    seen.reserve(ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
      if (ids[i] < 0)
        throw InputError(readError(
            file_, fmt::format("'id' of particle {} (0-based) is {}, expected >= 0", i, ids[i])));
      if (!seen.insert(ids[i]).second)
        throw InputError(readError(file_, fmt::format("duplicate particle id {}", ids[i])));
    }
  }

  template <class T>
  void readInteger(const char* name, std::vector<T>& out,
                   const std::vector<std::int64_t>& ids) const {
    readIntegralValues(pointArray(name, 1), name, out, &ids);
  }

  void throwNotFinite(const char* name, double value, std::int64_t id) const {
    throw InputError(
        readError(file_, fmt::format("{} in '{}' of particle id {}",
                                     std::isnan(value) ? "NaN" : "infinity", name, id)));
  }

  // positive: density and mass must be > 0 (a state the solver can start from).
  void readScalar(const char* name, std::vector<double>& out, const std::vector<std::int64_t>& ids,
                  bool positive = false) const {
    vtkDataArray* array = pointArray(name, 1);
    out.resize(static_cast<std::size_t>(n_));
    for (vtkIdType i = 0; i < n_; ++i) {
      const double v = array->GetComponent(i, 0);
      if (!std::isfinite(v)) throwNotFinite(name, v, ids[static_cast<std::size_t>(i)]);
      if (positive && !(v > 0.0)) {
        throw InputError(
            readError(file_, fmt::format("'{}' of particle id {} is {}: it must be > 0", name,
                                         ids[static_cast<std::size_t>(i)], v)));
      }
      out[static_cast<std::size_t>(i)] = v;
    }
  }

  void readVectorArray(vtkDataArray* array, const char* name, std::vector<Vec3>& out,
                       const std::vector<std::int64_t>& ids) const {
    out.resize(static_cast<std::size_t>(n_));
    for (vtkIdType i = 0; i < n_; ++i)
      for (int c = 0; c < 3; ++c) {
        const double v = array->GetComponent(i, c);
        if (!std::isfinite(v)) throwNotFinite(name, v, ids[static_cast<std::size_t>(i)]);
        out[static_cast<std::size_t>(i)][static_cast<std::size_t>(c)] = v;
      }
  }

  void readVector(const char* name, std::vector<Vec3>& out,
                  const std::vector<std::int64_t>& ids) const {
    readVectorArray(pointArray(name, 3), name, out, ids);
  }

  void readPositions(std::vector<Vec3>& out, const std::vector<std::int64_t>& ids) const {
    out.clear();
    if (n_ == 0) return;
    vtkPoints* points = polyData_->GetPoints();
    vtkDataArray* array = points ? points->GetData() : nullptr;
    if (array == nullptr) throw InputError(readError(file_, "points missing"));
    if (array->GetNumberOfComponents() != 3 || array->GetNumberOfTuples() != n_)
      throw InputError(readError(
          file_, fmt::format("points have {} components and {} tuples, expected 3 and {}",
                             array->GetNumberOfComponents(), array->GetNumberOfTuples(), n_)));
    readVectorArray(array, "points", out, ids);
  }

  // --- field data ---

  vtkDataArray* fieldArray(const char* name, int components, bool required) const {
    vtkFieldData* fieldData = polyData_->GetFieldData();
    vtkAbstractArray* abstract = fieldData ? fieldData->GetAbstractArray(name) : nullptr;
    if (abstract == nullptr) {
      if (!required) return nullptr;
      throw InputError(readError(file_, fmt::format("field data '{}' missing", name)));
    }
    auto* array = vtkDataArray::SafeDownCast(abstract);
    if (array == nullptr || array->GetNumberOfComponents() != components ||
        array->GetNumberOfTuples() != 1)
      throw InputError(readError(
          file_, fmt::format("field data '{}' must be one numeric tuple of {} component{}", name,
                             components, components == 1 ? "" : "s")));
    for (int c = 0; c < components; ++c)
      if (!std::isfinite(array->GetComponent(0, c)))
        throw InputError(readError(file_, fmt::format("field data '{}' is not finite", name)));
    return array;
  }

  double fieldScalar(const char* name) const {
    return fieldArray(name, 1, true)->GetComponent(0, 0);
  }

  Vec3 fieldVector(const char* name) const {
    vtkDataArray* array = fieldArray(name, 3, true);
    return {array->GetComponent(0, 0), array->GetComponent(0, 1), array->GetComponent(0, 2)};
  }

  void readFieldData(ParticleFileData& data) const {
    const double dimension = fieldScalar("dimension");
    if (dimension != 2 && dimension != 3)
      throw InputError(readError(
          file_, fmt::format("field data 'dimension' is {}, expected 2 or 3", dimension)));
    data.dimension = static_cast<int>(dimension);

    data.dx = fieldScalar("dx");
    if (!(data.dx > 0))
      throw InputError(
          readError(file_, fmt::format("field data 'dx' is {}, expected > 0", data.dx)));

    data.domainMin = fieldVector("domainMin");
    data.domainMax = fieldVector("domainMax");
    for (std::size_t c = 0; c < 3; ++c)
      if (data.domainMin[c] > data.domainMax[c])
        throw InputError(readError(
            file_, fmt::format("field data 'domainMin' ({}) exceeds 'domainMax' ({}) along {}",
                               data.domainMin[c], data.domainMax[c], "xyz"[c])));

    // Optional (absent: closed box): flags, each 0 or 1.
    const auto readFlags = [&](const char* name, auto& flags) {
      vtkDataArray* array = fieldArray(name, static_cast<int>(flags.size()), false);
      if (array == nullptr) return;
      for (std::size_t c = 0; c < flags.size(); ++c) {
        const double v = array->GetComponent(0, static_cast<int>(c));
        if (v != 0 && v != 1)
          throw InputError(readError(
              file_,
              fmt::format("field data '{}' component {} is {}, expected 0 or 1", name, c, v)));
        flags[c] = v == 1;
      }
    };
    readFlags("periodic", data.periodic);
    readFlags("outflow", data.outflow);

    data.referenceDepth = fieldScalar("referenceDepth");
    if (data.referenceDepth < 0)
      throw InputError(readError(
          file_,
          fmt::format("field data 'referenceDepth' is {}, expected >= 0", data.referenceDepth)));
    data.bedLevel = fieldScalar("bedLevel");

    // ParaView-style files from other tools may lack the time; it then means the start.
    if (vtkDataArray* time = fieldArray("TimeValue", 1, false))
      data.time = time->GetComponent(0, 0);

    // Optional too: a file without moving bodies (or from another tool) needs no names.
    vtkFieldData* fieldData = polyData_->GetFieldData();
    if (vtkAbstractArray* abstract =
            fieldData ? fieldData->GetAbstractArray("bodyNames") : nullptr) {
      auto* names = vtkStringArray::SafeDownCast(abstract);
      if (names == nullptr || names->GetNumberOfComponents() != 1)
        throw InputError(readError(file_, "field data 'bodyNames' must be a string array"));
      for (vtkIdType i = 0; i < names->GetNumberOfValues(); ++i)
        data.bodyNames.emplace_back(names->GetValue(i));
    }
    readSubdomain(data);
  }

  // Optional: the subdomain of a processor<N> file and the boxes of all (both or neither).
  void readSubdomain(ParticleFileData& data) const {
    vtkFieldData* fieldData = polyData_->GetFieldData();
    vtkDataArray* index = fieldArray("subdomain", 1, false);
    auto* boxes = fieldData ? vtkDataArray::SafeDownCast(fieldData->GetAbstractArray("subdomainBoxes"))
                            : nullptr;
    if (index == nullptr && boxes == nullptr) return;
    if (index == nullptr || boxes == nullptr || boxes->GetNumberOfComponents() != 6)
      throw InputError(readError(file_, "field data 'subdomain' and 'subdomainBoxes' (6 "
                                        "components a box) must come together"));
    const vtkIdType count = boxes->GetNumberOfTuples();
    const double subdomain = index->GetComponent(0, 0);
    if (!(subdomain >= 0 && subdomain < static_cast<double>(count)) ||
        subdomain != std::floor(subdomain))
      throw InputError(readError(
          file_, fmt::format("field data 'subdomain' is {}, expected 0 to {} (one of its "
                             "'subdomainBoxes')", subdomain, count - 1)));
    data.subdomain = static_cast<int>(subdomain);
    data.subdomainBoxes.resize(static_cast<std::size_t>(count));
    for (vtkIdType b = 0; b < count; ++b) {
      auto& box = data.subdomainBoxes[static_cast<std::size_t>(b)];
      for (int c = 0; c < 6; ++c) box[c] = boxes->GetComponent(b, c);
      for (int c = 0; c < 3; ++c)
        if (!std::isfinite(box[c]) || !std::isfinite(box[c + 3]) || box[c] > box[c + 3])
          throw InputError(readError(
              file_, fmt::format("field data 'subdomainBoxes' box {} is not a box (min {} max {} "
                                 "along {})", b, box[c], box[c + 3], "xyz"[c])));
    }
  }

  const std::filesystem::path& file_;
  vtkPolyData* polyData_;
  vtkIdType n_;
};

}  // namespace

ParticleFileData readParticles(const std::filesystem::path& file) {
  checkParticleFile(file);

  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  {
    VtkMessageScope messages;
    try {
      reader->Update();
    } catch (const std::exception& error) {
      // Last resort (an allocation VTK could not make); the checks above should prevent it.
      throw InputError(corruptError(file, error.what()));
    }
    const unsigned long code = reader->GetErrorCode();
    if (messages.hasErrors() || code != vtkErrorCode::NoError)
      throw InputError(corruptError(
          file, messages.reason(code != vtkErrorCode::NoError ? vtkErrorCodeText(code) : "")));
  }
  vtkPolyData* polyData = reader->GetOutput();
  if (polyData == nullptr) throw InputError(corruptError(file, "no PolyData in the file"));

  ParticleFileReader particleReader(file, polyData);
  ParticleFileData data = particleReader.read();

  // Files are written in id order, but a user tool may not keep it.
  const std::size_t n = data.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (!std::is_sorted(data.id.begin(), data.id.end())) {
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return data.id[a] < data.id[b]; });
    auto permute = [&](auto& values) {
      std::remove_reference_t<decltype(values)> sorted(n);
      for (std::size_t i = 0; i < n; ++i) sorted[i] = values[order[i]];
      values = std::move(sorted);
    };
    permute(data.position);
    permute(data.velocity);
    permute(data.density);
    permute(data.pressure);
    permute(data.mass);
    permute(data.kind);
    permute(data.body);
    permute(data.id);
    if (!data.referencePosition.empty()) permute(data.referencePosition);
    if (!data.ghostOffset.empty()) permute(data.ghostOffset);
  }
  return data;
}

}  // namespace sph::io
