// Which channels of an image file are read, by their names (issue 13): an OpenEXR file may hold
// layers ("diffuse.R", "specular.R", ...) beside or instead of the unnamed R, G, B, and CIE XYZ
// instead of RGB. The unnamed layer is the image where it has colour; else the one layer that has
// colour; several layers with colour and none unnamed is ambiguous and refused, and so is XYZ (its
// values are not RGB radiance). A layer's colour is its R, G, B (those it has) or its Y, then its
// A; channels of other names (Z, ...) are not read. A file whose channel names are none of these
// gives its first four channels.
#pragma once

#include <string>
#include <vector>

namespace pbrcheck {

struct ChannelChoice {
  std::vector<int> picked;         // the file's channels read, colour first, at most 4
  int alpha = -1;                  // the index in `picked` of the alpha channel, or -1
  std::vector<std::string> names;  // the names of `picked`
};

// `names` are the file's channel names in order, `alpha` OpenImageIO's alpha channel (or -1);
// `file` names the file in the InputError that an ambiguous or XYZ file gets.
ChannelChoice chooseChannels(const std::vector<std::string>& names, int alpha,
                             const std::string& file);

}  // namespace pbrcheck
