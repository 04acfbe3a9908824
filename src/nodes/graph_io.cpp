// Graph input and output nodes.
#include "engine/engine.h"
#include "engine/node_context.h"
#include "engine/node_registry.h"

namespace mm {
namespace {

void input_node(NodeContext& c, bool color) {
  const std::string& id = c.s("identifier");
  auto it = c.options.inputs.find(id);
  if (it != c.options.inputs.end() && it->second) {
    const Image& src = *it->second;
    Image img = (src.width() == c.width && src.height() == c.height)
                    ? src
                    : resize_bilinear(src, c.width, c.height);
    if (img.channels() != c.output_channels[0]) img = convert_channels(img, c.output_channels[0]);
    c.set_output(0, std::make_shared<Image>(std::move(img)));
    return;
  }
  c.warn("inputs", "graph input '" + id + "' is not bound; using its default value");
  Image& out = c.new_output(0);
  if (color) {
    Float4 v = c.f4("default");
    float* p = out.data();
    for (size_t i = 0, n = out.pixel_count(); i < n; ++i)
      for (int k = 0; k < 4; ++k) p[4 * i + k] = v[k];
  } else {
    std::fill(out.data(), out.data() + out.size(), c.f("default"));
  }
}

void input_color(NodeContext& c) {
  input_node(c, true);
}
void input_grayscale(NodeContext& c) {
  input_node(c, false);
}

// The value of a connectable exposed parameter: bound by the caller, else its default, in the
// parameter's declared type. Returned as the 1x1 RGBA value image value connections read.
void input_value(NodeContext& c) {
  const std::string& id = c.s("identifier");
  const GraphParam* gp = c.graph ? c.graph->find_param(id) : nullptr;
  if (!gp)
    c.fail("params.identifier",
           "value input refers to '" + id + "', which is not an exposed parameter of the graph");
  const int n = component_count(gp->type);
  if (n == 0)
    c.fail("params.identifier", "exposed parameter '" + id + "' is of type " +
                                    std::string(type_name(gp->type)) +
                                    "; a value input carries a bool, int or float type");
  Value v = gp->default_value;
  if (auto it = c.options.params.find(id); it != c.options.params.end()) v = it->second;
  auto cv = convert_value(v, gp->type);
  if (!cv)
    c.fail("params.identifier", "value " + describe(v) + " bound to exposed parameter '" + id +
                                    "' is not of its type " + std::string(type_name(gp->type)));
  auto img = std::make_shared<Image>(1, 1, 4);
  float* p = img->data();
  p[0] = p[1] = p[2] = 0.f;
  p[3] = 1.f;
  // A scalar fills RGB so gray consumers read it back through the RGB mean.
  if (n == 1)
    p[0] = p[1] = p[2] = float(component(*cv, 0));
  else
    for (int k = 0; k < n; ++k) p[k] = float(component(*cv, k));
  c.set_output(0, std::move(img));
}

void output_node(NodeContext& c) {
  const Image* in = c.inputs[0];
  if (!in) {
    // As Designer: an open output renders black (validation warned about it).
    Image& out = c.new_output(0);
    float* p = out.data();
    std::fill(p, p + out.size(), 0.f);
    if (out.channels() == 4)
      for (size_t i = 0, n = out.pixel_count(); i < n; ++i) p[4 * i + 3] = 1.f;
    return;
  }
  c.set_output(0, c.input_ref(0));  // no copy
}

}  // namespace

void register_graph_io_nodes(NodeRegistry& r) {
  r.add("input_color", input_color);
  r.add("input_grayscale", input_grayscale);
  r.add("input_value", input_value);
  r.add("output", output_node);
}

}  // namespace mm
