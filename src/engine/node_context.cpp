#include "engine/node_context.h"

#include <string>

namespace mm {

const Value& NodeContext::param(std::string_view name) const {
  for (size_t k = 0; k < def.params.size(); ++k)
    if (def.params[k].name == name) return params[k];
  internal_fail(
      ("node '" + def.name + "' has no catalog parameter '" + std::string(name) + "'").c_str(),
      __FILE__, __LINE__);
}

namespace {
template <typename T>
const T& get_as(const NodeContext& c, std::string_view name) {
  const Value& v = c.param(name);
  if (const T* p = std::get_if<T>(&v)) return *p;
  internal_fail(("parameter '" + std::string(name) + "' of '" + c.def.name + "' has type " +
                 std::string(type_name(type_of(v))))
                    .c_str(),
                __FILE__, __LINE__);
}
}  // namespace

float NodeContext::f(std::string_view n) const {
  return get_as<float>(*this, n);
}
Float2 NodeContext::f2(std::string_view n) const {
  return get_as<Float2>(*this, n);
}
Float3 NodeContext::f3(std::string_view n) const {
  return get_as<Float3>(*this, n);
}
Float4 NodeContext::f4(std::string_view n) const {
  return get_as<Float4>(*this, n);
}
int NodeContext::i(std::string_view n) const {
  return get_as<int32_t>(*this, n);
}
Int2 NodeContext::i2(std::string_view n) const {
  return get_as<Int2>(*this, n);
}
bool NodeContext::b(std::string_view n) const {
  return get_as<bool>(*this, n);
}
const std::string& NodeContext::s(std::string_view n) const {
  return get_as<std::string>(*this, n);
}
const Gradient& NodeContext::gradient(std::string_view n) const {
  return get_as<Gradient>(*this, n);
}
const Curve& NodeContext::curve(std::string_view n) const {
  return get_as<Curve>(*this, n);
}

const Image* NodeContext::input(std::string_view slot) const {
  int k = def.input_index(slot);
  MM_INTERNAL_ASSERT(k >= 0);
  return inputs[k];
}

Image& NodeContext::new_output(int index) {
  MM_INTERNAL_ASSERT(index >= 0 && index < static_cast<int>(outputs.size()));
  auto img = std::make_shared<Image>(width, height, output_channels[index]);
  Image& ref = *img;
  outputs[index] = std::move(img);
  return ref;
}

Image& NodeContext::new_output_uninit(int index) {
  MM_INTERNAL_ASSERT(index >= 0 && index < static_cast<int>(outputs.size()));
  auto img = std::make_shared<Image>(Image::uninitialized(width, height, output_channels[index]));
  Image& ref = *img;
  outputs[index] = std::move(img);
  return ref;
}

void NodeContext::set_output(int index, ImagePtr img) {
  MM_INTERNAL_ASSERT(index >= 0 && index < static_cast<int>(outputs.size()));
  outputs[index] = std::move(img);
}

void NodeContext::warn(std::string field, std::string message) const {
  if (!warnings) return;
  Diagnostic d;
  d.severity = Severity::Warning;
  d.node = node.id;
  d.field = std::move(field);
  d.message = std::move(message);
  warnings->push_back(std::move(d));
}

void NodeContext::fail(std::string field, std::string message) const {
  throw UserError(node.id, std::move(field), std::move(message));
}

}  // namespace mm
