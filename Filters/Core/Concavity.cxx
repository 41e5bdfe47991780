// SPDX-License-Identifier: GPL-3.0-or-later
#include "Concavity.h"

#include "InputError.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>

namespace ags
{
namespace
{

/// Pieces of a loop between consecutive corners (or the whole loop when it has none).
struct CurvePiece
{
  std::size_t first; ///< point index where the piece starts
  std::size_t last;  ///< point index where it ends
  double length;
  double segments;   ///< number of detection segments (a double: it is checked before use)
};

/// A loop as a closed curve parametrized by arclength, starting at its first corner.
struct LoopCurve
{
  std::vector<Point2> points;       ///< closed: points.back() repeats points.front()
  std::vector<double> arclength;    ///< cumulative, one per point
  std::vector<std::size_t> corners; ///< indices into points; corners[0] == 0 when any
  std::vector<CurvePiece> pieces;   ///< the loop cut at its corners
  double nodeCount = 0.0;           ///< detection nodes: the sum of the pieces' segments

  double Length() const { return arclength.back(); }

  /// The boundary point at arclength s (taken modulo the length).
  Point2 PointAt(double s) const
  {
    const double length = Length();
    s = std::fmod(s, length);
    if (s < 0.0)
    {
      s += length;
    }
    const auto next = std::upper_bound(arclength.begin(), arclength.end(), s);
    const std::size_t k = std::min<std::size_t>(
      static_cast<std::size_t>(next - arclength.begin()), points.size() - 1);
    const double span = arclength[k] - arclength[k - 1];
    const double t = span > 0.0 ? (s - arclength[k - 1]) / span : 0.0;
    return points[k - 1] + t * (points[k] - points[k - 1]);
  }
};

void CutIntoPieces(LoopCurve& curve, double spacing)
{
  std::vector<std::size_t> ends = curve.corners;
  if (ends.empty())
  {
    ends.push_back(0);
  }
  ends.push_back(curve.points.size() - 1);
  const bool closedCurve = curve.corners.empty();
  curve.pieces.reserve(ends.size() - 1);
  for (std::size_t k = 0; k + 1 < ends.size(); ++k)
  {
    const double length = curve.arclength[ends[k + 1]] - curve.arclength[ends[k]];
    // A smooth closed loop needs three segments to stay a loop.
    const double segments = std::max(closedCurve ? 3.0 : 1.0, std::ceil(length / spacing - 1e-9));
    curve.pieces.push_back({ ends[k], ends[k + 1], length, segments });
    curve.nodeCount += segments;
  }
}

LoopCurve MakeLoopCurve(const std::vector<Point2>& loop, double featureAngle, double spacing)
{
  const std::size_t m = loop.size();
  std::vector<std::size_t> cornerIndices;
  for (std::size_t i = 0; i < m; ++i)
  {
    const Point2& previous = loop[(i + m - 1) % m];
    const Point2& next = loop[(i + 1) % m];
    if (TurnAngle(loop[i] - previous, next - loop[i]) > featureAngle)
    {
      cornerIndices.push_back(i);
    }
  }
  const std::size_t start = cornerIndices.empty() ? 0 : cornerIndices.front();
  LoopCurve curve;
  curve.points.reserve(m + 1);
  curve.arclength.reserve(m + 1);
  for (std::size_t k = 0; k <= m; ++k)
  {
    curve.points.push_back(loop[(start + k) % m]);
    curve.arclength.push_back(
      k == 0 ? 0.0 : curve.arclength.back() + Length(curve.points[k] - curve.points[k - 1]));
  }
  curve.corners.reserve(cornerIndices.size());
  for (std::size_t c : cornerIndices)
  {
    curve.corners.push_back(c - start);
  }
  CutIntoPieces(curve, spacing);
  return curve;
}

/// A detection node before classification.
struct DetectionNode
{
  BoundaryNode node;
  double parameter; ///< arclength along the loop
  double spacing;   ///< detection spacing of its piece
  bool corner;
};

std::vector<DetectionNode> Discretize(const LoopCurve& curve)
{
  std::vector<DetectionNode> nodes;
  nodes.reserve(static_cast<std::size_t>(curve.nodeCount));
  const bool hasCorners = !curve.corners.empty();
  for (const CurvePiece& piece : curve.pieces)
  {
    const std::size_t segments = static_cast<std::size_t>(piece.segments);
    const double step = piece.length / static_cast<double>(segments);
    std::size_t k = piece.first;
    for (std::size_t j = 0; j < segments; ++j)
    {
      DetectionNode detection;
      detection.parameter = curve.arclength[piece.first] + static_cast<double>(j) * step;
      detection.spacing = step;
      detection.corner = hasCorners && j == 0;
      while (k + 1 < piece.last && curve.arclength[k + 1] <= detection.parameter)
      {
        ++k;
      }
      const double span = curve.arclength[k + 1] - curve.arclength[k];
      const double t = j == 0 ? 0.0 : (detection.parameter - curve.arclength[k]) / span;
      detection.node.position = curve.points[k] + t * (curve.points[k + 1] - curve.points[k]);
      nodes.push_back(detection);
    }
  }
  return nodes;
}

double InteriorAngle(Point2 previous, Point2 here, Point2 next)
{
  // The face lies to the left of the walk, so φ sweeps counter-clockwise from the leading
  // to the trailing neighbour.
  return CounterClockwiseAngle(next - here, previous - here);
}

/// One virtual reflex vertex per run of consecutive flagged non-corner nodes.
std::vector<DetectionNode> VirtualVertices(
  const LoopCurve& curve, const std::vector<DetectionNode>& nodes, const std::vector<bool>& flagged)
{
  const std::size_t n = nodes.size();
  const double length = curve.Length();
  std::vector<DetectionNode> result;
  auto place = [&](double parameter, double spacing) {
    DetectionNode vertex;
    vertex.parameter = std::fmod(parameter, length);
    vertex.spacing = spacing;
    vertex.corner = false;
    vertex.node.kind = VertexKind::VirtualReflex;
    vertex.node.position = curve.PointAt(parameter);
    vertex.node.interiorAngle = InteriorAngle(curve.PointAt(parameter - spacing),
      vertex.node.position, curve.PointAt(parameter + spacing));
    result.push_back(vertex);
  };

  const auto firstQuiet = std::find(flagged.begin(), flagged.end(), false);
  if (firstQuiet == flagged.end())
  {
    // A smooth loop concave all round (a small circular hole): split it in four, as the
    // paper does for circular inner loops.
    for (int quarter = 0; quarter < 4; ++quarter)
    {
      place(quarter * length / 4.0, nodes.front().spacing);
    }
    return result;
  }
  // Scan cyclically from a quiet node, so that no run is cut by the scan's start.
  const std::size_t start = static_cast<std::size_t>(firstQuiet - flagged.begin());
  double parameterSum = 0.0;
  std::size_t runLength = 0;
  for (std::size_t step = 1; step <= n; ++step)
  {
    const std::size_t i = (start + step) % n;
    if (flagged[i])
    {
      // Unwrap parameters past the loop's start so that the average stays inside the run.
      const double unwrapped = nodes[i].parameter + (i < start ? length : 0.0);
      parameterSum += unwrapped;
      ++runLength;
      continue;
    }
    if (runLength > 0)
    {
      place(parameterSum / static_cast<double>(runLength), nodes[(i + n - 1) % n].spacing);
      parameterSum = 0.0;
      runLength = 0;
    }
  }
  return result;
}

/// Adds the virtual vertices to the loop's nodes in arclength order; a virtual vertex that
/// lands on a node (within `coincident`) relabels that node instead.
std::vector<BoundaryNode> Merge(
  std::vector<DetectionNode> nodes, std::vector<DetectionNode> virtuals, double coincident)
{
  auto byParameter = [](const DetectionNode& a, const DetectionNode& b) {
    return a.parameter < b.parameter;
  };
  std::sort(virtuals.begin(), virtuals.end(), byParameter);
  std::vector<DetectionNode> inserted;
  for (const DetectionNode& vertex : virtuals)
  {
    const auto at = std::lower_bound(nodes.begin(), nodes.end(), vertex.parameter - coincident,
      [](const DetectionNode& a, double p) { return a.parameter < p; });
    if (at != nodes.end() && std::fabs(at->parameter - vertex.parameter) <= coincident)
    {
      at->node.kind = VertexKind::VirtualReflex;
    }
    else
    {
      inserted.push_back(vertex);
    }
  }
  std::vector<DetectionNode> merged;
  merged.reserve(nodes.size() + inserted.size());
  std::merge(nodes.begin(), nodes.end(), inserted.begin(), inserted.end(),
    std::back_inserter(merged), byParameter);
  std::vector<BoundaryNode> result;
  result.reserve(merged.size());
  for (const DetectionNode& detection : merged)
  {
    result.push_back(detection.node);
  }
  return result;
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

  // Parametrize every loop and check the node budget before allocating any node.
  std::vector<std::vector<LoopCurve>> curves(faces.size());
  double total = 0.0;
  double largest = 0.0;
  std::size_t largestLoop = 0;
  std::size_t loopCount = 0;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    for (const FaceLoop& loop : faces[f].loops)
    {
      curves[f].push_back(MakeLoopCurve(loop.points, options.featureAngle, spacing));
      const double count = curves[f].back().nodeCount;
      total += count;
      if (count > largest)
      {
        largest = count;
        largestLoop = loop.inputLoop;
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

  ConcavityResult result;
  std::size_t loopsDone = 0;
  for (std::size_t f = 0; f < faces.size(); ++f)
  {
    const Face& face = faces[f];
    MarkedFace marked{ face.faceId, face.frame, {} };
    for (std::size_t l = 0; l < face.loops.size(); ++l)
    {
      const LoopCurve& curve = curves[f][l];
      std::vector<DetectionNode> nodes = Discretize(curve);
      const std::size_t n = nodes.size();
      std::vector<bool> flagged(n, false);
      for (std::size_t i = 0; i < n; ++i)
      {
        BoundaryNode& node = nodes[i].node;
        node.interiorAngle = InteriorAngle(
          nodes[(i + n - 1) % n].node.position, node.position, nodes[(i + 1) % n].node.position);
        const bool reflex = IsReflex(node.interiorAngle, options.angleTolerance);
        if (nodes[i].corner)
        {
          node.kind = reflex ? VertexKind::Reflex : VertexKind::Corner;
          ++result.cornerCount;
          result.reflexCornerCount += reflex ? 1 : 0;
        }
        else
        {
          flagged[i] = reflex;
        }
      }

      MarkedLoop markedLoop{ face.loops[l].inputLoop, face.loops[l].isHole, {} };
      markedLoop.nodes.reserve(n);
      if (std::find(flagged.begin(), flagged.end(), true) == flagged.end())
      {
        for (const DetectionNode& detection : nodes)
        {
          markedLoop.nodes.push_back(detection.node);
        }
      }
      else
      {
        const std::vector<DetectionNode> virtuals = VirtualVertices(curve, nodes, flagged);
        result.virtualReflexCount += virtuals.size();
        markedLoop.nodes = Merge(std::move(nodes), virtuals, 1e-9 * curve.Length());
      }
      marked.loops.push_back(std::move(markedLoop));
      ReportProgress(progress, static_cast<double>(++loopsDone) / static_cast<double>(loopCount));
    }
    result.faces.push_back(std::move(marked));
  }
  return result;
}

} // namespace ags
