// OBJ vertices through VTK's reader (faces ignored).
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include "core/common/error.h"
#include "core/io/formats.h"
#include "core/io/vtk_errors.h"

namespace ps::io {

PointData read_obj(const std::string& path) {
  vtkNew<vtkOBJReader> reader;
  reader->SetFileName(path.c_str());
  VtkErrorCatcher errors(reader);
  reader->Update();
  errors.throw_if_failed(path);
  vtkPolyData* poly = reader->GetOutput();
  PointData d;
  vtkIdType n = poly->GetNumberOfPoints();
  d.positions.resize(std::size_t(n));
  for (vtkIdType i = 0; i < n; ++i) poly->GetPoint(i, d.positions[std::size_t(i)].data());
  if (vtkDataArray* nor = poly->GetPointData()->GetNormals(); nor && nor->GetNumberOfTuples() == n) {
    d.normals.resize(std::size_t(n));
    for (vtkIdType i = 0; i < n; ++i) nor->GetTuple(i, d.normals[std::size_t(i)].data());
  }
  return d;
}

}  // namespace ps::io
