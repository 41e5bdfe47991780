// SPDX-License-Identifier: GPL-3.0-or-later
// Parts per face and time against CGAL's convex partitions (issue 5's comparison): the
// virtual faces of stages 1-3 from the notch diagram, the dent diagram and the minimum
// partition into rectangles (rectilinear faces), beside CGAL optimal_convex_partition_2
// (under 100 vertices), approx_convex_partition_2 (Hertel-Mehlhorn) and
// greene_approx_convex_partition_2 (single-loop faces), on the bundled faces and on
// skylines. Prints Markdown tables.
// Usage: BenchPartitions <Data dir> name:element_size ...
#include "BenchTiming.h"
#include "Skyline.h"
#include "SkylinePolyData.h"
#include "vtkConcavityMarker.h"
#include "vtkNotchDiagramBuilder.h"
#include "vtkVirtualFacePartitioner.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Partition_traits_2.h>
#include <CGAL/partition_2.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <iterator>
#include <list>
#include <string>
#include <vector>

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Traits = CGAL::Partition_traits_2<Kernel>;
using CgalPolygon = Traits::Polygon_2;
constexpr int Repetitions = 3; ///< timings are medians

/// Stages 1-3: the number of virtual faces, or -1 when the diagram refuses the face. Stage 2
/// on `threads` threads (0: every core).
double VirtualFaces(vtkPolyData* face, double elementSize,
  int diagramType = vtkNotchDiagramBuilder::NOTCH, int threads = 0)
{
  vtkNew<vtkConcavityMarker> marker;
  marker->SetInputData(face);
  marker->SetElementSize(elementSize);
  vtkNew<vtkNotchDiagramBuilder> diagram;
  diagram->SetDiagramType(diagramType);
  diagram->SetNumberOfThreads(threads);
  diagram->SetInputConnection(marker->GetOutputPort());
  vtkNew<vtkVirtualFacePartitioner> partition;
  partition->SetInputConnection(diagram->GetOutputPort());
  partition->Update();
  vtkDataArray* count = partition->GetOutput()->GetFieldData()->GetArray("VirtualFaceCount");
  return count ? count->GetTuple1(0) : -1.0;
}

/// The face's single loop as a counter-clockwise CGAL polygon (empty for multiloop faces).
CgalPolygon PolygonOf(vtkPolyData* face)
{
  CgalPolygon polygon;
  if (face->GetNumberOfLines() + face->GetNumberOfPolys() != 1)
  {
    return polygon;
  }
  vtkNew<vtkIdList> ids;
  vtkCellArray* cells = face->GetNumberOfLines() ? face->GetLines() : face->GetPolys();
  cells->GetCellAtId(0, ids);
  for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
  {
    double p[3];
    face->GetPoint(ids->GetId(i), p);
    const Kernel::Point_2 q(p[0], p[1]);
    if (polygon.is_empty() || (q != *std::prev(polygon.vertices_end()) && q != *polygon.vertices_begin()))
    {
      polygon.push_back(q);
    }
  }
  if (polygon.is_clockwise_oriented())
  {
    polygon.reverse_orientation();
  }
  return polygon;
}

template <typename Partition>
std::size_t Parts(const CgalPolygon& polygon, Partition partition)
{
  std::list<CgalPolygon> parts;
  partition(polygon.vertices_begin(), polygon.vertices_end(), std::back_inserter(parts), Traits());
  return parts.size();
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s DataDir name:element_size ...\n", argv[0]);
    return 1;
  }
  if (argc > 2)
  {
    std::printf("Parts per face: virtual faces (stages 1-3) from three diagrams against CGAL's convex partitions\n\n");
    std::printf("| face | input points | notch | dent | minimum rectangles | CGAL optimal | CGAL approx (Hertel-Mehlhorn) | CGAL Greene |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
  }
  for (int a = 2; a < argc; ++a)
  {
    const std::string item = argv[a];
    const std::string name = item.substr(0, item.find(':'));
    const double elementSize = std::stod(item.substr(item.find(':') + 1));
    vtkNew<vtkXMLPolyDataReader> reader;
    reader->SetFileName((std::string(argv[1]) + "/" + name + ".vtp").c_str());
    reader->Update();
    vtkPolyData* face = reader->GetOutput();
    const CgalPolygon polygon = PolygonOf(face);
    const bool singleLoop = polygon.size() >= 3 && polygon.is_simple();
    auto count = [](double parts) { return parts < 0.0 ? std::string("-") : std::to_string(std::lround(parts)); };
    auto cgal = [&](bool applies, const std::function<std::size_t()>& parts) {
      return applies ? std::to_string(parts()) : std::string("-");
    };
    // Faces that are not rectilinear are refused with an error: not shown here.
    vtkObject::GlobalWarningDisplayOff();
    const double rectangles = VirtualFaces(face, elementSize, vtkNotchDiagramBuilder::MINIMUM_RECTANGLES);
    vtkObject::GlobalWarningDisplayOn();
    std::printf("| %s | %lld | %s | %s | %s | %s | %s | %s |\n", name.c_str(),
      static_cast<long long>(face->GetNumberOfPoints()), count(VirtualFaces(face, elementSize)).c_str(),
      count(VirtualFaces(face, elementSize, vtkNotchDiagramBuilder::DENT)).c_str(),
      count(rectangles).c_str(),
      cgal(singleLoop && polygon.size() < 100, [&] {
        return Parts(polygon, [](auto... args) { return CGAL::optimal_convex_partition_2(args...); });
      }).c_str(),
      cgal(singleLoop, [&] {
        return Parts(polygon, [](auto... args) { return CGAL::approx_convex_partition_2(args...); });
      }).c_str(),
      cgal(singleLoop, [&] {
        return Parts(polygon, [](auto... args) { return CGAL::greene_approx_convex_partition_2(args...); });
      }).c_str());
  }

  std::printf("\nSkylines: time of stages 1-3 against CGAL's approximations, median of 3 runs; stage 2 on every core, "
              "and on one in the 1-thread column; CGAL on one\n\n");
  std::printf("| vertices | virtual faces | stages 1-3 ms | stages 1-3 ms, 1 thread | CGAL approx parts | approx ms | CGAL Greene parts | Greene ms |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (std::size_t n = 1000; n <= 100000; n *= 10)
  {
    const std::vector<ags::Point2> outline = ags::bench::Skyline(n);
    const auto face = ags::bench::SkylinePolyData(outline);
    CgalPolygon polygon;
    for (const ags::Point2& p : outline)
    {
      polygon.push_back(Kernel::Point_2(p.x, p.y));
    }
    double faces = 0.0;
    std::size_t approx = 0;
    std::size_t greene = 0;
    const double ours = ags::bench::MedianSeconds(Repetitions, [&] { faces = VirtualFaces(face, 10.0); });
    const double oneThread = ags::bench::MedianSeconds(
      Repetitions, [&] { VirtualFaces(face, 10.0, vtkNotchDiagramBuilder::NOTCH, 1); });
    // Hertel-Mehlhorn here grows quadratically (186 s at 10^5 vertices): skipped there.
    const double approxTime = n <= 10000 ? ags::bench::MedianSeconds(Repetitions, [&] {
      approx = Parts(polygon, [](auto... args) { return CGAL::approx_convex_partition_2(args...); });
    })
                                         : -1.0;
    const double greeneTime = ags::bench::MedianSeconds(Repetitions, [&] {
      greene = Parts(polygon, [](auto... args) { return CGAL::greene_approx_convex_partition_2(args...); });
    });
    char approxText[64] = "-";
    char approxMs[64] = "-";
    if (approxTime >= 0.0)
    {
      std::snprintf(approxText, sizeof(approxText), "%zu", approx);
      std::snprintf(approxMs, sizeof(approxMs), "%.1f", 1e3 * approxTime);
    }
    std::printf("| %zu | %.0f | %.1f | %.1f | %s | %s | %zu | %.1f |\n", outline.size(), faces, 1e3 * ours,
      1e3 * oneThread, approxText, approxMs, greene, 1e3 * greeneTime);
    std::fflush(stdout);
  }
  return 0;
}
