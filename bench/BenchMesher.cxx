// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 4 (vtkSubmapTFIMesher): transfinite-interpolation throughput on one four-sided face,
// vtkPolyData output included, and the four stages on rectilinear skylines with the
// interval assignment's share. Prints Markdown tables.
// Usage: BenchMesher tfi <quads> [repetitions]   (one size per process, for its peak memory)
//        BenchMesher skylines <max vertices> [repetitions]
#include "BenchTiming.h"
#include "Skyline.h"
#include "SkylinePolyData.h"
#include "SubmapMesher.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkConcavityMarker.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkNotchDiagramBuilder.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSubmapTFIMesher.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVirtualFacePartitioner.h"

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace
{
using ags::bench::MedianSeconds;

double PeakMemoryMiB()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

/// A square as the partitioner outputs it: one virtual face with its four corners.
vtkSmartPointer<vtkPolyData> SquarePartition(double side, double elementSize)
{
  auto partition = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& [x, y] : { std::pair{ 0.0, 0.0 }, { side, 0.0 }, { side, side }, { 0.0, side } })
  {
    points->InsertNextPoint(x, y, 0.0);
  }
  vtkNew<vtkCellArray> polys;
  const vtkIdType ids[] = { 0, 1, 2, 3 };
  polys->InsertNextCell(4, ids);
  partition->SetPoints(points);
  partition->SetPolys(polys);
  vtkNew<vtkUnsignedCharArray> kind;
  kind->SetName("VertexKind");
  for (int k = 0; k < 4; ++k)
  {
    kind->InsertNextValue(1);
  }
  partition->GetPointData()->AddArray(kind);
  for (const char* name : { "VirtualFaceId", "FaceId" })
  {
    vtkNew<vtkIdTypeArray> id;
    id->SetName(name);
    id->InsertNextValue(0);
    partition->GetCellData()->AddArray(id);
  }
  vtkNew<vtkDoubleArray> size;
  size->SetName("ElementSize");
  size->InsertNextValue(elementSize);
  partition->GetFieldData()->AddArray(size);
  return partition;
}

void BenchTransfinite(double quads, int repetitions)
{
  const double side = std::round(std::sqrt(quads));
  const vtkSmartPointer<vtkPolyData> partition = SquarePartition(side, 1.0);
  vtkNew<vtkSubmapTFIMesher> mesher;
  mesher->SetInputData(partition);
  mesher->ComputeQualityOff();
  const double filter = MedianSeconds(repetitions, [&] {
    mesher->Modified();
    mesher->Update();
  });
  vtkPolyData* mesh = mesher->GetOutput();
  const double cells = static_cast<double>(mesh->GetNumberOfCells());
  // What the output holds: points, connectivity and offsets, cell and point arrays.
  const double outputMiB = static_cast<double>(mesh->GetActualMemorySize()) / 1024.0;
  const std::vector<ags::Point2> corners{ { 0, 0 }, { side, 0 }, { side, side }, { 0, side } };
  ags::SubmapOptions options;
  options.elementSize = 1.0;
  const double core = MedianSeconds(repetitions,
    [&] { ags::MeshSubmap(corners, std::vector<bool>(4, true), { { 0, 1, 2, 3 } }, options); });
  std::printf("| %.0f | %.1f | %.1f | %.1f | %.1f | %.0f | %.0f |\n", cells, 1e3 * core, 1e3 * filter,
    1e-6 * cells / core, 1e-6 * cells / filter, outputMiB, PeakMemoryMiB());
}

void BenchSkylines(std::size_t maxVertices, int repetitions)
{
  constexpr double ElementSize = 10.0;
  std::printf("| vertices | virtual faces | quads | stage 1 ms | stage 2 ms | stage 3 ms | stage 4 ms | core: check ms | topology ms | interval assignment ms | placement ms | fill ms | components | min scaled Jacobian | peak MiB |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (std::size_t n = 1000; n <= maxVertices; n *= 10)
  {
    vtkNew<vtkConcavityMarker> marker;
    marker->SetInputData(ags::bench::SkylinePolyData(ags::bench::Skyline(n)));
    marker->SetElementSize(ElementSize);
    vtkNew<vtkNotchDiagramBuilder> builder;
    builder->SetInputConnection(marker->GetOutputPort());
    vtkNew<vtkVirtualFacePartitioner> partitioner;
    partitioner->SetInputConnection(builder->GetOutputPort());
    vtkNew<vtkSubmapTFIMesher> mesher;
    mesher->SetInputConnection(partitioner->GetOutputPort());
    auto timed = [&](vtkAlgorithm* stage) {
      return MedianSeconds(repetitions, [&] {
        stage->Modified();
        stage->Update();
      });
    };
    const double stage1 = timed(marker);
    const double stage2 = timed(builder);
    const double stage3 = timed(partitioner);
    const double stage4 = timed(mesher);
    vtkFieldData* fields = mesher->GetOutput()->GetFieldData();
    const double virtualFaces =
      partitioner->GetOutput()->GetFieldData()->GetArray("VirtualFaceCount")->GetTuple1(0);
    // The core's phases: the core run on the partition, as the filter runs it.
    vtkPolyData* partition = partitioner->GetOutput();
    std::vector<ags::Point2> points(static_cast<std::size_t>(partition->GetNumberOfPoints()));
    std::vector<bool> vertices(points.size());
    vtkDataArray* kinds = partition->GetPointData()->GetArray("VertexKind");
    for (vtkIdType p = 0; p < partition->GetNumberOfPoints(); ++p)
    {
      double x[3];
      partition->GetPoint(p, x);
      points[static_cast<std::size_t>(p)] = { x[0], x[1] };
      vertices[static_cast<std::size_t>(p)] = kinds->GetTuple1(p) != 0.0;
    }
    std::vector<std::vector<std::size_t>> cycles;
    const vtkIdType* ids;
    vtkIdType size;
    for (partition->GetPolys()->InitTraversal(); partition->GetPolys()->GetNextCell(size, ids);)
    {
      cycles.emplace_back(ids, ids + size);
    }
    ags::SubmapOptions options;
    options.elementSize = ElementSize;
    const ags::SubmapMesh mesh = ags::MeshSubmap(points, vertices, cycles, options);
    std::printf("| %zu | %.0f | %.0f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %zu | %.3f | %.0f |\n", n,
      virtualFaces, fields->GetArray("QuadCount")->GetTuple1(0), 1e3 * stage1, 1e3 * stage2,
      1e3 * stage3, 1e3 * stage4, 1e3 * mesh.seconds.check, 1e3 * mesh.seconds.topology,
      1e3 * mesh.seconds.assignment, 1e3 * mesh.seconds.placement, 1e3 * mesh.seconds.fill, mesh.componentCount,
      fields->GetArray("MinScaledJacobian")->GetTuple1(0), PeakMemoryMiB());
    std::fflush(stdout);
  }
}

} // namespace

int main(int argc, char* argv[])
{
  const std::string mode = argc > 1 ? argv[1] : "";
  const int repetitions = argc > 3 ? std::atoi(argv[3]) : 3;
  if (mode == "tfi")
  {
    const double quads = argc > 2 ? std::atof(argv[2]) : 1e6;
    BenchTransfinite(quads, repetitions);
    return 0;
  }
  if (mode == "tfi-header")
  {
    std::printf("| quads | core ms | filter ms | core M quads/s | filter M quads/s | output MiB | peak MiB |\n");
    std::printf("|---:|---:|---:|---:|---:|---:|---:|\n");
    return 0;
  }
  if (mode == "skylines")
  {
    BenchSkylines(argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 100000, repetitions);
    return 0;
  }
  std::fprintf(stderr, "usage: BenchMesher tfi-header | tfi <quads> [repetitions] | skylines <max vertices> [repetitions]\n");
  return 2;
}
