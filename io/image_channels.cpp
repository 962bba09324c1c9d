#include "io/image_channels.h"

#include <algorithm>
#include <map>

#include "io/error.h"

namespace pbrcheck {
namespace {

// "diffuse.R" is channel R of layer "diffuse"; "R" is of the unnamed layer "". OpenEXR's layer
// names may themselves hold dots ("light1.diffuse.R"): the channel is after the last.
struct Layer {
  std::map<std::string, int> channels;  // base name -> index in the file
  int find(const std::string& base) const {
    const auto it = channels.find(base);
    return it == channels.end() ? -1 : it->second;
  }
  bool isXyz() const { return find("X") >= 0 && find("Z") >= 0 && find("R") < 0; }
  bool hasColour() const {
    return find("R") >= 0 || find("G") >= 0 || (find("Y") >= 0 && !isXyz());
  }
};

std::map<std::string, Layer> layersOf(const std::vector<std::string>& names) {
  std::map<std::string, Layer> layers;
  for (int i = 0; i < static_cast<int>(names.size()); ++i) {
    const auto dot = names[i].rfind('.');
    const std::string layer = dot == std::string::npos ? "" : names[i].substr(0, dot);
    layers[layer].channels.emplace(dot == std::string::npos ? names[i] : names[i].substr(dot + 1),
                                   i);
  }
  return layers;
}

std::string layerList(const std::map<std::string, Layer>& layers) {
  std::string list;
  for (const auto& [name, layer] : layers)
    if (layer.hasColour()) list += (list.empty() ? "" : ", ") + (name.empty() ? "(unnamed)" : name);
  return list;
}

[[noreturn]] void refuseXyz(const std::string& file, const std::string& layer) {
  throw InputError(file + ": the channels" + (layer.empty() ? "" : " of layer \"" + layer + "\"") +
                   " are CIE X, Y, Z, not R, G, B: convert the image to linear RGB first "
                   "(pbrcheck does not take XYZ as RGB)");
}

// Colour R, G, B (those present) or Y, then A: a layer's channels as a file without layers is
// read.
ChannelChoice fromLayer(const Layer& layer, const std::string& prefix) {
  ChannelChoice choice;
  const auto add = [&](const std::string& base) {
    choice.picked.push_back(layer.find(base));
    choice.names.push_back(prefix.empty() ? base : prefix + "." + base);
  };
  if (layer.find("R") >= 0 || layer.find("G") >= 0) {
    for (const char* base : {"R", "G", "B"})
      if (layer.find(base) >= 0) add(base);
  } else {
    add("Y");
  }
  if (layer.find("A") >= 0) {
    choice.alpha = static_cast<int>(choice.picked.size());
    add("A");
  }
  return choice;
}

}  // namespace

ChannelChoice chooseChannels(const std::vector<std::string>& names, int alpha,
                             const std::string& file) {
  const auto layers = layersOf(names);
  const bool layered = layers.size() > 1 || (layers.size() == 1 && !layers.begin()->first.empty());
  if (!layered) {
    const Layer& only = layers.empty() ? Layer{} : layers.begin()->second;
    if (only.hasColour()) return fromLayer(only, "");
    if (only.isXyz()) refuseXyz(file, "");
    ChannelChoice choice;  // names it does not know: OpenImageIO's order, alpha first four
    for (int c = 0; c < std::min<int>(static_cast<int>(names.size()), 4); ++c) {
      choice.picked.push_back(c);
      choice.names.push_back(names[c]);
    }
    choice.alpha = alpha < static_cast<int>(choice.picked.size()) ? alpha : -1;
    return choice;
  }
  const auto unnamed = layers.find("");
  if (unnamed != layers.end() && unnamed->second.hasColour()) return fromLayer(unnamed->second, "");
  const Layer* only = nullptr;
  std::string only_name;
  int with_colour = 0;
  for (const auto& [name, layer] : layers) {
    if (layer.hasColour()) {
      ++with_colour;
      only = &layer;
      only_name = name;
    }
  }
  if (with_colour == 1) return fromLayer(*only, only_name);
  if (with_colour == 0) {
    for (const auto& [name, layer] : layers)
      if (layer.isXyz()) refuseXyz(file, name);
    throw InputError(file + ": no colour channels (R, G, B or Y) in any layer");
  }
  throw InputError(file + ": " + std::to_string(with_colour) + " layers hold colour (" +
                   layerList(layers) +
                   ") and there is no unnamed R, G, B: which one is the image is ambiguous; "
                   "extract one (e.g. oiiotool FILE --ch LAYER.R,LAYER.G,LAYER.B -o OUT.exr)");
}

}  // namespace pbrcheck
