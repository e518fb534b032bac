#pragma once
// The paper's three warehouse layouts, generated for a given size (paper Fig. 3):
//  - restricted: long single-entry aisles of storage above the home band, stations below;
//  - open_top: as restricted, with open space at the top so aisles can be entered from both ends;
//  - open: a grid layout of storage blocks with cross aisles.
// At 27x50, 61x100 and 125x150 they equal the authors' maps cell for cell (the 27x50 restricted
// map with its station rows as 's', consistent with the 61x100 restricted map).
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
// `size_override` ("HxW") applies to layout names. Throws InputError for an unknown name or file.
LoadedMap load_map_spec(const std::string& spec, const MapOptions& options = {},
                        const std::string& size_override = "");

}  // namespace m2m
