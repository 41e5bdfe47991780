// SPDX-License-Identifier: GPL-3.0-or-later
#include "Concavity.h"

#include "InputError.h"
#include "Threads.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <numeric>
#include <sstream>

namespace ags
{
namespace
{

/// A loop as a closed curve parametrized by arclength, starting at its first corner. It
/// refers to the face's points rather than copying them: memory, not arithmetic, is what
/// costs on large faces.
class LoopCurve
{
public:
  LoopCurve(const std::vector<Point2>& loop, double featureAngle, double spacing)
    : Loop(loop)
  {
    const std::size_t m = loop.size();
    for (std::size_t i = 0; i < m; ++i)
    {
      const Point2& previous = loop[(i + m - 1) % m];
      const Point2& next = loop[(i + 1) % m];
      if (TurnAngle(loop[i] - previous, next - loop[i]) > featureAngle)
      {
        this->Corners.push_back(i);
      }
    }
    this->Start = this->Corners.empty() ? 0 : this->Corners.front();
    for (std::size_t& corner : this->Corners)
    {
      corner -= this->Start;
    }
    this->Arclength.resize(m + 1, 0.0);
    for (std::size_t k = 1; k <= m; ++k)
    {
      this->Arclength[k] = this->Arclength[k - 1] + ags::Length(this->Point(k) - this->Point(k - 1));
    }
    this->ForEachPiece(spacing, [this](std::size_t, std::size_t, double, std::size_t segments) {
      this->NodeCount += static_cast<double>(segments);
    });
  }

  /// The k-th point from the start, k in [0, m] (k = m is the start again).
  const Point2& Point(std::size_t k) const { return this->Loop[(this->Start + k) % this->Loop.size()]; }
  double ArclengthAt(std::size_t k) const { return this->Arclength[k]; }
  double Length() const { return this->Arclength.back(); }
  bool HasCorners() const { return !this->Corners.empty(); }
  /// The index in the face loop's points of the point the curve starts at.
  std::size_t StartIndex() const { return this->Start; }
  double DetectionNodeCount() const { return this->NodeCount; }

  /// The segment and fraction at arclength s (taken modulo the length).
  InputPlace PlaceAt(double s) const
  {
    s = std::fmod(s, this->Length());
    if (s < 0.0)
    {
      s += this->Length();
    }
    const auto next = std::upper_bound(this->Arclength.begin(), this->Arclength.end(), s);
    const std::size_t k = std::min<std::size_t>(
      static_cast<std::size_t>(next - this->Arclength.begin()), this->Arclength.size() - 1);
    const double span = this->Arclength[k] - this->Arclength[k - 1];
    return { k - 1, span > 0.0 ? (s - this->Arclength[k - 1]) / span : 0.0 };
  }
  Point2 PointAt(const InputPlace& place) const
  {
    const Point2& a = this->Point(place.segment);
    return a + place.t * (this->Point(place.segment + 1) - a);
  }
  /// The boundary point at arclength s (taken modulo the length).
  Point2 PointAt(double s) const { return this->PointAt(this->PlaceAt(s)); }

  /// Calls visit(first, last, length, segments) for each piece between consecutive corners
  /// (the whole loop when it has none), with its number of detection segments.
  template <typename Visit>
  void ForEachPiece(double spacing, Visit visit) const
  {
    const std::size_t m = this->Loop.size();
    const std::size_t pieces = this->Corners.empty() ? 1 : this->Corners.size();
    for (std::size_t p = 0; p < pieces; ++p)
    {
      const std::size_t first = this->Corners.empty() ? 0 : this->Corners[p];
      const std::size_t last = p + 1 < this->Corners.size() ? this->Corners[p + 1] : m;
      const double length = this->Arclength[last] - this->Arclength[first];
      // A smooth closed loop needs three segments to stay a loop. The count is checked
      // against the node budget as a double before anything is allocated.
      const double segments =
        std::max(this->Corners.empty() ? 3.0 : 1.0, std::ceil(length / spacing - 1e-9));
      visit(first, last, length, static_cast<std::size_t>(std::min(segments, 1e18)));
    }
  }

private:
  const std::vector<Point2>& Loop;
  std::size_t Start = 0;
  std::vector<std::size_t> Corners; ///< point indices from the start; Corners[0] == 0
  std::vector<double> Arclength;    ///< cumulative, one per point from the start, m + 1
  double NodeCount = 0.0;
};

/// Detection nodes of one loop: output nodes plus their arclength parameters and their
/// places on the input polyline.
struct Discretization
{
  std::vector<BoundaryNode> nodes;
  std::vector<double> parameters;
  std::vector<InputPlace> places;
};

Discretization Discretize(const LoopCurve& curve, double spacing)
{
  Discretization result;
  const auto count = static_cast<std::size_t>(curve.DetectionNodeCount());
  result.nodes.reserve(count);
  result.parameters.reserve(count);
  result.places.reserve(count);
  curve.ForEachPiece(
    spacing, [&](std::size_t first, std::size_t last, double length, std::size_t segments) {
      const double step = length / static_cast<double>(segments);
      std::size_t k = first;
      for (std::size_t j = 0; j < segments; ++j)
      {
        const double parameter = curve.ArclengthAt(first) + static_cast<double>(j) * step;
        while (k + 1 < last && curve.ArclengthAt(k + 1) <= parameter)
        {
          ++k;
        }
        BoundaryNode node;
        const double span = curve.ArclengthAt(k + 1) - curve.ArclengthAt(k);
        const InputPlace place{ k, j == 0 ? 0.0 : (parameter - curve.ArclengthAt(k)) / span };
        node.position = curve.PointAt(place);
        node.kind = curve.HasCorners() && j == 0 ? VertexKind::Corner : VertexKind::Boundary;
        result.nodes.push_back(node);
        result.parameters.push_back(parameter);
        result.places.push_back(place);
      }
    });
  return result;
}

double InteriorAngle(Point2 previous, Point2 here, Point2 next)
{
  // The face lies to the left of the walk, so φ sweeps counter-clockwise from the leading
  // to the trailing neighbour.
  return CounterClockwiseAngle(next - here, previous - here);
}

/// A virtual reflex vertex and where it goes along the loop.
struct VirtualVertex
{
  BoundaryNode node;
  double parameter;
  InputPlace place;
};

/// One virtual reflex vertex per run of consecutive flagged non-corner nodes, at the run's
/// average arclength, its angle measured at the detection spacing; or, where the bend the
/// run lies on (the run and the nodes beside it that turn the same way) turns by 135
/// degrees or more, one per right angle or so of it, each at the turn-weighted arclength of
/// its share of the bend. A U-shaped bend, two fillets closer than the detection spacing,
/// turns by two: with one vertex in its middle, the fillets stayed in the virtual faces as
/// vertices of 215 to 235 degrees, and their cells folded.
std::vector<VirtualVertex> VirtualVertices(
  const LoopCurve& curve, const Discretization& detection, const std::vector<bool>& flagged)
{
  const std::size_t n = detection.nodes.size();
  const double length = curve.Length();
  // The spacing after node i (its piece's step).
  auto spacingAfter = [&](std::size_t i) {
    return (i + 1 < n ? detection.parameters[i + 1] : length) - detection.parameters[i];
  };
  std::vector<VirtualVertex> result;
  auto place = [&](double parameter, double spacing) {
    VirtualVertex vertex;
    vertex.parameter = std::fmod(parameter, length);
    vertex.place = curve.PlaceAt(parameter);
    vertex.node.kind = VertexKind::VirtualReflex;
    vertex.node.position = curve.PointAt(vertex.place);
    vertex.node.interiorAngle = InteriorAngle(
      curve.PointAt(parameter - spacing), vertex.node.position, curve.PointAt(parameter + spacing));
    result.push_back(vertex);
  };

  const auto firstQuiet = std::find(flagged.begin(), flagged.end(), false);
  if (firstQuiet == flagged.end())
  {
    // A smooth loop concave all round (a small circular hole): split it in four, as the
    // paper does for circular inner loops.
    for (int quarter = 0; quarter < 4; ++quarter)
    {
      place(quarter * length / 4.0, spacingAfter(0));
    }
    return result;
  }
  auto turnAt = [&](std::size_t i) { return detection.nodes[i].interiorAngle - 180.0; };
  // The arclength from node `from` forward to node `to`.
  auto along = [&](std::size_t from, std::size_t to) {
    return std::fmod(detection.parameters[to] - detection.parameters[from] + length, length);
  };
  // A node beside a run is part of its bend while it turns the same way, by a degree or
  // more, and is neither a corner nor flagged.
  auto onBend = [&](std::size_t i) {
    return !flagged[i] && detection.nodes[i].kind == VertexKind::Boundary && turnAt(i) >= 1.0;
  };
  auto placeOnBend = [&](const std::vector<double>& runParameters, std::size_t first, std::size_t last) {
    // The bend's nodes in order, with parameters unwrapped to increase along it. A bend
    // that holds another run too (a small hole, concave all round but for a few nodes
    // just below the rule) keeps one vertex per run.
    std::vector<std::pair<std::size_t, double>> bend;
    std::size_t i = (first + n - 1) % n;
    for (; onBend(i) && bend.size() + runParameters.size() < n; i = (i + n - 1) % n)
    {
      const std::size_t next = bend.empty() ? first : bend.back().first;
      const double nextParameter = bend.empty() ? runParameters.front() : bend.back().second;
      bend.emplace_back(i, nextParameter - along(i, next));
    }
    bool holdsAnotherRun = flagged[i] && i != last;
    std::reverse(bend.begin(), bend.end());
    for (std::size_t k = 0; k < runParameters.size(); ++k)
    {
      bend.emplace_back((first + k) % n, runParameters[k]);
    }
    for (i = (last + 1) % n; onBend(i) && bend.size() < n; i = (i + 1) % n)
    {
      const auto& [previous, previousParameter] = bend.back();
      bend.emplace_back(i, previousParameter + along(previous, i));
    }
    holdsAnotherRun = holdsAnotherRun || (flagged[i] && i != first);
    double turn = 0.0;
    for (const auto& [node, parameter] : bend)
    {
      turn += turnAt(node);
    }
    const long shares = std::lround(turn / 90.0);
    if (shares <= 1 || holdsAnotherRun || bend.size() >= n)
    {
      const double sum = std::accumulate(runParameters.begin(), runParameters.end(), 0.0);
      place(sum / static_cast<double>(runParameters.size()), spacingAfter(last));
      return;
    }
    // Each node goes to the share its turn's middle falls in.
    double turned = 0.0;
    double weighted = 0.0;
    double shareTurn = 0.0;
    auto shareOf = [&](double middle) { return std::min(shares - 1, static_cast<long>(shares * middle / turn)); };
    for (std::size_t k = 0; k < bend.size(); ++k)
    {
      const auto& [node, parameter] = bend[k];
      weighted += turnAt(node) * parameter;
      shareTurn += turnAt(node);
      turned += turnAt(node);
      const bool lastOfShare =
        k + 1 == bend.size() || shareOf(turned + 0.5 * turnAt(bend[k + 1].first)) != shareOf(turned - 0.5 * turnAt(node));
      if (lastOfShare)
      {
        place(weighted / shareTurn, spacingAfter(node));
        weighted = 0.0;
        shareTurn = 0.0;
      }
    }
  };

  // Scan cyclically from a quiet node, so that no run is cut by the scan's start.
  const std::size_t start = static_cast<std::size_t>(firstQuiet - flagged.begin());
  std::vector<double> runParameters;
  for (std::size_t step = 1; step <= n; ++step)
  {
    const std::size_t i = (start + step) % n;
    if (flagged[i])
    {
      // Unwrap parameters past the loop's start so that the average stays inside the run.
      runParameters.push_back(detection.parameters[i] + (i < start ? length : 0.0));
      continue;
    }
    if (!runParameters.empty())
    {
      const std::size_t last = (i + n - 1) % n;
      placeOnBend(runParameters, (last + n + 1 - runParameters.size()) % n, last);
      runParameters.clear();
    }
  }
  return result;
}

/// Adds the virtual vertices to the loop's nodes in arclength order; a virtual vertex that
/// lands on a node (within `coincident`) relabels that node instead, the loop's first node
/// too when the vertex lies just short of the loop's end (`length`), at the same point.
Discretization Merge(const Discretization& detection, std::vector<VirtualVertex> virtuals,
  double length, double coincident)
{
  for (VirtualVertex& vertex : virtuals)
  {
    if (vertex.parameter > length - coincident)
    {
      vertex.parameter -= length;
    }
  }
  std::sort(virtuals.begin(), virtuals.end(),
    [](const VirtualVertex& a, const VirtualVertex& b) { return a.parameter < b.parameter; });
  const std::vector<double>& parameters = detection.parameters;
  Discretization merged;
  merged.nodes.reserve(detection.nodes.size() + virtuals.size());
  merged.parameters.reserve(detection.nodes.size() + virtuals.size());
  merged.places.reserve(detection.nodes.size() + virtuals.size());
  auto add = [&merged](const BoundaryNode& node, double parameter, const InputPlace& place) {
    merged.nodes.push_back(node);
    merged.parameters.push_back(parameter);
    merged.places.push_back(place);
  };
  auto addDetection = [&](std::size_t from, std::size_t to) {
    for (std::size_t i = from; i < to; ++i)
    {
      add(detection.nodes[i], parameters[i], detection.places[i]);
    }
  };
  std::size_t next = 0;
  for (const VirtualVertex& vertex : virtuals)
  {
    const std::size_t at = static_cast<std::size_t>(
      std::lower_bound(parameters.begin(), parameters.end(), vertex.parameter - coincident) -
      parameters.begin());
    addDetection(next, at);
    next = at;
    if (at < parameters.size() && std::fabs(parameters[at] - vertex.parameter) <= coincident)
    {
      addDetection(at, at + 1);
      merged.nodes.back().kind = VertexKind::VirtualReflex;
      ++next;
    }
    else
    {
      add(vertex.node, vertex.parameter, vertex.place);
    }
  }
  addDetection(next, parameters.size());
  return merged;
}

std::string Quote(double value)
{
  std::ostringstream s;
  s << value;
  return s.str();
}

} // namespace

void CheckOptions(const ConcavityOptions& options)
{
  if (!std::isfinite(options.elementSize) || options.elementSize <= 0.0)
  {
    throw InputError("ElementSize must be a positive number, got " + Quote(options.elementSize));
  }
  if (!(options.detectionSizeFactor > 0.0 && options.detectionSizeFactor <= 1.0))
  {
    throw InputError("DetectionSizeFactor must lie in (0, 1], got " +
      Quote(options.detectionSizeFactor));
  }
  if (!(options.angleTolerance >= 0.0 && options.angleTolerance < 90.0))
  {
    throw InputError("AngleTolerance must lie in [0, 90) degrees, got " +
      Quote(options.angleTolerance));
  }
  if (!(options.featureAngle >= 0.0 && options.featureAngle < 180.0))
  {
    throw InputError("FeatureAngle must lie in [0, 180) degrees, got " +
      Quote(options.featureAngle));
  }
}

ConcavityResult MarkConcavity(
  const std::vector<Face>& faces, const ConcavityOptions& options, const ProgressCallback& progress)
{
  CheckOptions(options);
  const double spacing = options.detectionSizeFactor * options.elementSize;
  // The faces on the threads, each into its own slot, so that the result does not depend
  // on their number; only the calling thread reports.
  const std::size_t threads = ThreadCount(options.threads, faces.size(), 1);

  // Parametrize every loop and check the node budget before allocating any node.
  std::vector<std::vector<LoopCurve>> curves(faces.size());
  ForEachItem(faces.size(), threads, [&](std::size_t, std::size_t f) {
    curves[f].reserve(faces[f].loops.size());
    for (const FaceLoop& loop : faces[f].loops)
    {
      curves[f].emplace_back(loop.points, options.featureAngle, spacing);
    }
  }, [](std::size_t) {});
  double total = 0.0;
  double largest = 0.0;
  std::size_t largestLoop = 0;
  std::size_t loopCount = 0;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    for (std::size_t l = 0; l < faces[f].loops.size(); ++l)
    {
      const double count = curves[f][l].DetectionNodeCount();
      total += count;
      if (count > largest)
      {
        largest = count;
        largestLoop = faces[f].loops[l].inputLoop;
      }
      ++loopCount;
    }
  }
  if (total > static_cast<double>(options.maximumNodeCount))
  {
    std::ostringstream s;
    s << "ElementSize " << options.elementSize << " is too small: the boundary discretization at "
      << spacing << " would need " << total << " nodes (loop " << largestLoop << " alone "
      << largest << "), above the limit MaximumNodeCount = " << options.maximumNodeCount
      << "; increase ElementSize or MaximumNodeCount";
    throw InputError(s.str());
  }

  // Each face's marked loops and counts, summed in face order afterwards.
  std::vector<ConcavityResult> ofFace(faces.size());
  std::atomic<std::size_t> loopsDone{ 0 };
  ChunkProgress loopProgress(progress, 0.0, 1.0, 1);
  ForEachItem(faces.size(), threads, [&](std::size_t thread, std::size_t f) {
    const Face& face = faces[f];
    ConcavityResult& result = ofFace[f];
    MarkedFace marked{ face.faceId, face.frame, {} };
    for (std::size_t l = 0; l < face.loops.size(); ++l)
    {
      const LoopCurve& curve = curves[f][l];
      Discretization detection = Discretize(curve, spacing);
      std::vector<BoundaryNode>& nodes = detection.nodes;
      const std::size_t n = nodes.size();
      std::vector<bool> flagged(n, false);
      bool anyFlagged = false;
      for (std::size_t i = 0; i < n; ++i)
      {
        BoundaryNode& node = nodes[i];
        node.interiorAngle =
          InteriorAngle(nodes[(i + n - 1) % n].position, node.position, nodes[(i + 1) % n].position);
        const bool reflex = IsReflex(node.interiorAngle, options.angleTolerance);
        if (node.kind == VertexKind::Corner)
        {
          ++result.cornerCount;
          if (reflex)
          {
            node.kind = VertexKind::Reflex;
            ++result.reflexCornerCount;
          }
        }
        else if (reflex)
        {
          flagged[i] = true;
          anyFlagged = true;
        }
      }

      MarkedLoop markedLoop{ face.loops[l].inputLoop, face.loops[l].isHole, {} };
      // The face loop runs from the same first point as the input, backwards if reversed.
      const std::size_t m = face.loops[l].points.size();
      markedLoop.reversedInput = face.loops[l].reversed;
      markedLoop.firstInputPoint =
        markedLoop.reversedInput ? (m - curve.StartIndex()) % m : curve.StartIndex();
      if (anyFlagged)
      {
        std::vector<VirtualVertex> virtuals = VirtualVertices(curve, detection, flagged);
        result.virtualReflexCount += virtuals.size();
        detection = Merge(detection, std::move(virtuals), curve.Length(), 1e-9 * curve.Length());
      }
      markedLoop.nodes = std::move(detection.nodes);
      markedLoop.inputPlaces = std::move(detection.places);
      marked.loops.push_back(std::move(markedLoop));
      loopProgress.Step(thread, ++loopsDone, loopCount);
    }
    result.faces.push_back(std::move(marked));
  }, [](std::size_t) {});
  ConcavityResult result;
  result.faces.reserve(faces.size());
  for (ConcavityResult& face : ofFace)
  {
    result.faces.push_back(std::move(face.faces.front()));
    result.cornerCount += face.cornerCount;
    result.reflexCornerCount += face.reflexCornerCount;
    result.virtualReflexCount += face.virtualReflexCount;
  }
  return result;
}

} // namespace ags
