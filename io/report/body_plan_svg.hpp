#pragma once
// The body plan of a hull as a standalone SVG 1.1 document, like the SMP manual's computer offset
// plots (Figures 9-11).
#include <string>

#include "engine/hull/hull.hpp"

namespace seasweep::io {

struct BodyPlanOptions {
  std::string title;        // Data Card Set 3; the hull's name when empty. Any text: it is escaped.
  double width_px = 800.0;  // the document's `width`; the height follows the drawing's aspect ratio
};

// Drawing convention (the manual's Figures 9-11): the viewBox is in metres and true scale (one
// uniform scale, so beam and draft keep their ratio), with the centreline at drawing X = 0 and the
// design waterline at drawing Y = 0. A station forward of midship (x_from_fp < Lpp/2) is drawn on
// the right at X = +y, one at or aft of midship mirrored on the left at X = -y; in both, Y = -z
// (SVG's Y axis points down). Offsets are drawn exactly as given: X = ±y, Y = -z, no offset or scale.
//
// Each station is one `<g class="station fore|aft">` (in input order, fore to aft) holding its
// `<title>`, a `<polyline>` through its offset points in the manual's order when it has two or more,
// and one `<circle>` per offset point. The extreme stations carry no offsets (Hull's rule), so their
// groups hold only the title. A fully submerged section (a bulb, manual Fig. 5) draws the same way,
// from its top centreplane point round to the bottom one; a Hull has no tunnel or multi-hull sections.
// Labels give the SMP station number x_from_fp / (Lpp/20), one per run of identical neighbouring
// contours ("0.5–9.5"); where labels would overlap, the less round numbers are left out (each
// station's `<title>` still names it).
std::string body_plan_svg(const engine::Hull& hull, const BodyPlanOptions& options = {});

// `text` with &, <, >, " and ' replaced by entities, characters XML 1.0 forbids (controls other
// than tab, LF and CR) dropped and invalid UTF-8 (e.g. a Latin-1 deck title) replaced by U+FFFD.
std::string xml_escape(const std::string& text);

}  // namespace seasweep::io
