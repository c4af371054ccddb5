#include "renderer/inset_layout.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "renderer/panel_layout.h"

namespace blocksim::renderer {
namespace {

constexpr double kOverlapCost = 1e9;

PanelLayout InsetPanel(const Inset& inset, const Rect& plot, const Theme& theme,
                       const TextMeasurer& measurer) {
  PanelLayout panel;
  panel.plot = SnapToPixelCentres(plot);
  panel.tick_length = 0.7 * theme.tick_length;
  LayoutTicks(inset.x0, inset.x1, inset.y0, inset.y1, theme.inset_font, theme, measurer, &panel);
  return panel;
}

// Room that the inset's tick labels take around its plot, measured on a trial layout, plus `pad`.
Margins SurroundOf(const PanelLayout& panel, const TextMeasurer& measurer, double pad) {
  const Margins m = MarginsOf(panel, measurer);
  return {m.left + pad, m.top + pad, m.right + pad, m.bottom + pad};
}

std::array<Point, 4> Corners(const Rect& r) {
  return {Point{r.left, r.top}, Point{r.right, r.top}, Point{r.right, r.bottom},
          Point{r.left, r.bottom}};
}

double LengthInside(Point a, Point b, const Rect& rect) {
  double length = 0;
  for (const Polyline& piece : ClipPolyline(std::vector<Point>{a, b}, rect)) {
    if (piece.size() == 2) length += std::hypot(piece[1].x - piece[0].x, piece[1].y - piece[0].y);
  }
  return length;
}

// Corner pairs whose line crosses neither box and runs no more than `slack` pixels over the
// inset's backdrop (its tick labels), at most two of them.
std::vector<std::pair<Point, Point>> Connectors(const Rect& source, const Rect& frame,
                                                const Rect& backdrop, double slack) {
  // A line that only touches a box at its own corner does not cross it: test shrunken boxes.
  const Rect source_inside = source.Inflated(-1);
  const Rect frame_inside = frame.Inflated(-1);
  const auto source_corners = Corners(source);
  const auto frame_corners = Corners(frame);
  std::vector<std::pair<Point, Point>> lines;
  for (std::size_t k = 0; k < 4 && lines.size() < 2; ++k) {
    const Point a = source_corners[k];
    const Point b = frame_corners[k];
    if (!SegmentIntersectsRect(a, b, source_inside) && !SegmentIntersectsRect(a, b, frame_inside) &&
        LengthInside(a, b, backdrop) <= slack) {
      lines.emplace_back(a, b);
    }
  }
  return lines;
}

Rect Intersection(const Rect& a, const Rect& b) {
  return {std::max(a.left, b.left), std::max(a.top, b.top), std::min(a.right, b.right),
          std::min(a.bottom, b.bottom)};
}

}  // namespace

std::vector<InsetLayout> LayoutInsets(const Axes& axes, const std::vector<LineStyle>& styles,
                                      const PanelLayout& main, const Theme& theme,
                                      const TextMeasurer& measurer) {
  std::vector<InsetLayout> insets;
  const Rect area = main.plot.Inflated(-theme.legend_inset);
  const double pad = 0.3 * theme.inset_font;
  for (const Inset& inset : axes.insets) {
    InsetLayout layout;
    layout.source = Intersection({main.x.ToPixel(inset.x0), main.y.ToPixel(inset.y1),
                                  main.x.ToPixel(inset.x1), main.y.ToPixel(inset.y0)},
                                 main.plot);

    // The plot and backdrop of the inset, scaled by `scale`, in `corner`.
    struct Placement {
      Rect plot;
      Rect backdrop;
      double cost;
    };
    const auto place = [&](InsetLocation corner, double scale) {
      const double w = scale * inset.width_fraction * main.plot.width();
      const double h = scale * inset.height_fraction * main.plot.height();
      const Margins room =
          SurroundOf(InsetPanel(inset, {0, 0, w, h}, theme, measurer), measurer, pad);
      const double outer_w = room.left + w + room.right;
      const double outer_h = room.top + h + room.bottom;
      const bool right =
          corner == InsetLocation::kUpperRight || corner == InsetLocation::kLowerRight;
      const bool lower =
          corner == InsetLocation::kLowerLeft || corner == InsetLocation::kLowerRight;
      const double left = right ? area.right - outer_w : area.left;
      const double top = lower ? area.bottom - outer_h : area.top;
      Placement placement{
          {left + room.left, top + room.top, left + room.left + w, top + room.top + h},
          {left, top, left + outer_w, top + outer_h},
          0};
      placement.cost = DataCovered(placement.backdrop, main);
      if (OverlapArea(placement.backdrop, layout.source.Inflated(2)) > 0) {
        placement.cost += kOverlapCost;
      }
      for (const InsetLayout& earlier : insets) {
        if (OverlapArea(placement.backdrop, earlier.backdrop) > 0) placement.cost += kOverlapCost;
      }
      return placement;
    };

    Placement chosen = place(inset.location, 1);
    if (inset.location == InsetLocation::kBest) {
      // The least covering corner; when every corner hides the zoomed rectangle, smaller insets
      // are tried, down to half the size.
      chosen.cost = std::numeric_limits<double>::infinity();
      for (double scale : {1.0, 0.9, 0.8, 0.7, 0.6, 0.5}) {
        Placement best{{}, {}, std::numeric_limits<double>::infinity()};
        for (InsetLocation corner : {InsetLocation::kUpperRight, InsetLocation::kUpperLeft,
                                     InsetLocation::kLowerLeft, InsetLocation::kLowerRight}) {
          const Placement candidate = place(corner, scale);
          if (candidate.cost < best.cost) best = candidate;
        }
        if (scale == 1.0) chosen = best;
        if (best.cost < kOverlapCost) {
          chosen = best;
          break;
        }
      }
    }
    layout.backdrop = chosen.backdrop;
    layout.panel = InsetPanel(inset, chosen.plot, theme, measurer);
    layout.panel.grid = axes.grid;
    AddSeriesPaths(axes.series, styles, &layout.panel);
    if (layout.source.width() > 0 && layout.source.height() > 0) {
      layout.connectors = Connectors(layout.source, layout.panel.plot, layout.backdrop, 3 * pad);
    } else {
      layout.source = {};  // the zoomed rectangle lies outside the plot: nothing to outline
    }
    insets.push_back(std::move(layout));
  }
  return insets;
}

}  // namespace blocksim::renderer
