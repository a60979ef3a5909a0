#include "core/io/vtp.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkIdList.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "core/io/vtk_errors.h"

namespace ps::io {

namespace {
vtkSmartPointer<vtkDoubleArray> make_array(const std::string& name, int comps, const std::vector<double>& v) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name.c_str());
  a->SetNumberOfComponents(comps);
  a->SetNumberOfTuples(vtkIdType(v.size() / std::size_t(comps)));
  std::copy(v.begin(), v.end(), a->GetPointer(0));
  return a;
}
}  // namespace

void write_vtp(const std::string& path, const PointData& data) {
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  const vtkIdType n = vtkIdType(data.positions.size());
  vtkIdType nl = 0;
  for (const Polyline& l : data.lines) nl += vtkIdType(l.points.size());
  pts->SetNumberOfPoints(n + nl);
  for (vtkIdType i = 0; i < n; ++i) pts->SetPoint(i, data.positions[std::size_t(i)].data());
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < n; ++i) verts->InsertNextCell(1, &i);
  poly->SetPoints(pts);
  poly->SetVerts(verts);

  // Polyline points follow the cloud points; arrays get zeros there.
  if (!data.lines.empty()) {
    vtkNew<vtkCellArray> lines;
    vtkNew<vtkIntArray> tags;
    tags->SetName("line_tag");
    vtkIdType at = n;
    for (const Polyline& l : data.lines) {
      std::vector<vtkIdType> ids;
      for (const Vec3& p : l.points) {
        pts->SetPoint(at, p.data());
        ids.push_back(at++);
      }
      lines->InsertNextCell(vtkIdType(ids.size()), ids.data());
      tags->InsertNextValue(l.tag);
    }
    poly->SetLines(lines);
    // Cell data: one value per cell, vertices first, then lines.
    vtkNew<vtkIntArray> celltags;
    celltags->SetName("line_tag");
    for (vtkIdType i = 0; i < n; ++i) celltags->InsertNextValue(-1);
    for (vtkIdType i = 0; i < tags->GetNumberOfTuples(); ++i) celltags->InsertNextValue(tags->GetValue(i));
    poly->GetCellData()->AddArray(celltags);
    if (std::any_of(data.lines.begin(), data.lines.end(), [](const Polyline& l) { return l.kind != line_kind::plain; })) {
      vtkNew<vtkIntArray> kinds;
      kinds->SetName("line_kind");
      for (vtkIdType i = 0; i < n; ++i) kinds->InsertNextValue(-1);
      for (const Polyline& l : data.lines) kinds->InsertNextValue(l.kind);
      poly->GetCellData()->AddArray(kinds);
    }
  }
  auto padded = [&](const std::vector<double>& v, int comps) {
    std::vector<double> out(v);
    out.resize(std::size_t(n + nl) * std::size_t(comps), 0.0);
    return out;
  };
  if (!data.normals.empty()) {
    std::vector<double> flat;
    for (const Vec3& v : data.normals) flat.insert(flat.end(), {v.x(), v.y(), v.z()});
    auto a = make_array("Normals", 3, padded(flat, 3));
    poly->GetPointData()->SetNormals(a);
  }
  for (const Array& a : data.arrays) poly->GetPointData()->AddArray(make_array(a.name, a.components, padded(a.values, a.components)));

  write_atomically(path, [&](const std::string& temp) {
    vtkNew<vtkXMLPolyDataWriter> w;
    w->SetFileName(temp.c_str());
    w->SetInputData(poly);
    w->SetDataModeToAppended();
    w->SetCompressorTypeToZLib();
    VtkErrorCatcher errors(w);
    int ok = w->Write();
    require(ok == 1 && !errors.failed(), path + ": writing failed");
  });
}

PointData read_vtp(const std::string& path) {
  std::error_code ec;
  require(std::filesystem::exists(path, ec), path + ": no such file");
  {
    // VTK's XML reader reports a truncated file as an empty data set, not as an error: a complete VTK
    // XML file always ends with its closing tag, so check for it.
    std::ifstream in(path, std::ios::binary | std::ios::ate);
    require(bool(in), path + ": cannot be read");
    std::streamoff size = in.tellg();
    std::streamoff back = std::min<std::streamoff>(size, 256);
    std::string tail(std::size_t(back), '\0');
    in.seekg(size - back);
    in.read(tail.data(), back);
    require(tail.find("</VTKFile>") != std::string::npos,
            path + ": cannot be read (truncated VTK XML file: no closing </VTKFile>)");
  }
  vtkNew<vtkXMLPolyDataReader> reader;
  VtkErrorCatcher errors(reader);
  require(reader->CanReadFile(path.c_str()) == 1, path + ": cannot be read (not a VTK XML PolyData file)");
  reader->SetFileName(path.c_str());
  reader->Update();
  errors.throw_if_failed(path);
  require(reader->GetErrorCode() == 0, path + ": cannot be read (corrupt or truncated VTK XML file)");
  vtkPolyData* poly = reader->GetOutput();
  require(poly != nullptr, path + ": cannot be read");
  // Points that belong to polylines come after the vertices; read the vertices as the cloud.
  vtkIdType nverts = poly->GetNumberOfVerts();
  vtkIdType n = nverts > 0 ? nverts : poly->GetNumberOfPoints();
  if (nverts > 0 && poly->GetNumberOfLines() == 0) n = poly->GetNumberOfPoints();
  PointData d;
  d.positions.resize(std::size_t(n));
  for (vtkIdType i = 0; i < n; ++i) poly->GetPoint(i, d.positions[std::size_t(i)].data());
  vtkPointData* pd = poly->GetPointData();
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a) {
    vtkDataArray* arr = pd->GetArray(a);
    if (!arr || !arr->GetName()) continue;
    int c = arr->GetNumberOfComponents();
    // A damaged file may declare arrays shorter than the points, or normals that are not vectors.
    require(arr->GetNumberOfTuples() >= n, path + ": cannot be read (point array '" + std::string(arr->GetName()) +
                                               "' has " + std::to_string(arr->GetNumberOfTuples()) + " values for " +
                                               std::to_string(n) + " points)");
    const bool normal = arr == pd->GetNormals() || std::string(arr->GetName()) == "Normals";
    require(!normal || c == 3, path + ": cannot be read (normals with " + std::to_string(c) + " components)");
    std::vector<double> v(std::size_t(n) * std::size_t(c));
    for (vtkIdType i = 0; i < n; ++i)
      for (int k = 0; k < c; ++k) v[std::size_t(i) * std::size_t(c) + std::size_t(k)] = arr->GetComponent(i, k);
    if (normal) {
      d.normals.resize(std::size_t(n));
      for (vtkIdType i = 0; i < n; ++i) d.normals[std::size_t(i)] = Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    } else {
      d.add(arr->GetName(), c, std::move(v));
    }
  }
  if (vtkCellArray* lines = poly->GetLines()) {
    // Cell data covers the vertices first, then the lines (as write_vtp lays them out).
    auto cell_ints = [&](const char* name) { return vtkIntArray::SafeDownCast(poly->GetCellData()->GetArray(name)); };
    vtkIntArray* tags = cell_ints("line_tag");
    vtkIntArray* kinds = cell_ints("line_kind");
    const vtkIdType first_line = poly->GetNumberOfVerts();
    auto it = vtk::TakeSmartPointer(lines->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell()) {
      vtkIdList* ids = it->GetCurrentCell();
      Polyline l;
      for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
        require(ids->GetId(k) >= 0 && ids->GetId(k) < poly->GetNumberOfPoints(),
                path + ": cannot be read (a polyline names point " + std::to_string(ids->GetId(k)) + " of " +
                    std::to_string(poly->GetNumberOfPoints()) + ")");
        Vec3 p;
        poly->GetPoint(ids->GetId(k), p.data());
        l.points.push_back(p);
      }
      const vtkIdType cell = first_line + vtkIdType(d.lines.size());
      if (tags && cell < tags->GetNumberOfTuples()) l.tag = tags->GetValue(cell);
      if (kinds && cell < kinds->GetNumberOfTuples()) l.kind = kinds->GetValue(cell);
      d.lines.push_back(std::move(l));
    }
  }
  return d;
}

}  // namespace ps::io
