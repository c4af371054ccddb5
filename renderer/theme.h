#pragma once
// Sizes and colours of everything that is not data, scaled from the figure's font size f with
// matplotlib's default proportions (10 pt text: 3.5 pt ticks, 4 pt label pad, 6 pt title pad).

#include "renderer/color.h"

namespace blocksim::renderer {

struct Theme {
  double tick_font;
  double label_font;
  double title_font;
  double figure_title_font;
  double legend_font;
  double inset_font;

  double tick_length;
  double tick_pad;       // tick end to tick label
  double label_pad;      // tick labels to axis label
  double title_pad;      // plot top to title baseline region
  double outer_pad;      // figure edge to anything
  double panel_gap;      // least space between neighbouring axes' labels
  double legend_pad;     // legend border to its entries
  double legend_inset;   // plot edge to legend border
  double legend_handle;  // length of the line sample
  double legend_handle_gap;
  double legend_row_gap;

  Color text{0x1a, 0x1a, 0x1a};
  Color spine{0x1a, 0x1a, 0x1a};
  Color grid{0xdd, 0xdd, 0xdd};
  Color legend_face{0xff, 0xff, 0xff, 0xcc};
  Color legend_edge{0xcc, 0xcc, 0xcc};
  Color zoom_outline{0x55, 0x55, 0x55};
  Color background{0xff, 0xff, 0xff};
};

inline Theme ThemeFor(double f) {
  return Theme{.tick_font = f,
               .label_font = f,
               .title_font = 1.2 * f,
               .figure_title_font = 1.4 * f,
               .legend_font = 0.9 * f,
               .inset_font = 0.75 * f,
               .tick_length = 0.35 * f,
               .tick_pad = 0.35 * f,
               .label_pad = 0.4 * f,
               .title_pad = 0.6 * f,
               .outer_pad = 0.6 * f,
               .panel_gap = 1.0 * f,
               .legend_pad = 0.5 * f,
               .legend_inset = 0.5 * f,
               .legend_handle = 2.0 * f,
               .legend_handle_gap = 0.8 * f,
               .legend_row_gap = 0.45 * f};
}

}  // namespace blocksim::renderer
