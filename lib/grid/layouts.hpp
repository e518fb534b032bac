#pragma once
// The paper's three warehouse layouts, generated for a given size (paper §V, Fig. 3):
//  - restricted: long single-entry aisles of storage above the home band, stations below;
//  - open_top: as restricted, with open space at the top so aisles can be entered from both ends;
//  - open: storage rows alternating with cross aisles, so every aisle is open along its length.
// At 27x50, 61x100 and 125x150 they equal the authors' maps cell for cell (the 27x50 restricted
// map with its station rows as 's', consistent with the 61x100 restricted map).
//
// The rule, read off the authors' eight paper-format maps and the 27x50 kiva file, top to bottom:
//  1. one wall row `@@@...`;
//  2. open_top only: `open` free rows `...` (2 at 27 rows, 3 at 61 and 125 rows; generalised as
//     2 below 44 rows, the midpoint of 27 and 61, else 3);
//  3. storage rows filling the rest: `e@e@...` (restricted, open_top); for open, rows alternate
//     `e@e@...` and `.e.e...`, starting with `e@`;
//  4. the home band, 6 rows: free, home, home, free, home, free, where a home row tiles the
//     authors' 50-column pattern `.rr.r.rr.rrr.r.rr.r.r.rrr.r.r.rr.rr.r.rr.r.rr.r.rr` (31 homes);
//  5. `dock` station rows `s@s@...`: 6, 9, 12 at widths 50, 100, 150, exactly 3 + 3*width/50,
//     generalised as 3 + round(3*width/50).
// Patterns are truncated at the right edge for other widths. Sizes with fewer than 4 columns or
// less than one storage row are rejected; so are sizes over the limits of map_io.hpp.
#include <optional>
#include <string>
#include <vector>

#include "grid/grid.hpp"
#include "grid/map_io.hpp"

namespace m2m {

// "restricted", "open_top", "open"; the default size is 27x50.
std::vector<std::string> layout_names();
bool is_layout_name(const std::string& name);
// Throws InputError when the size cannot hold the layout.
Grid make_layout(const std::string& name, int height, int width);

// A map spec from a config or the command line: a layout name ("restricted"), a layout with a size
// ("open-61x100", "open_top-125x150"), or a path to a map file in any supported format.
// `size_override` ("HxW") applies to layout names (it wins over a size in the name; with a file it
// is an error). Layouts are named "restricted-27x50", files by their base name. Throws InputError
// for an unknown name (suggesting the nearest layout name), a malformed size or a bad file.
LoadedMap load_map_spec(const std::string& spec, const MapOptions& options = {},
                        const std::string& size_override = "");

}  // namespace m2m
