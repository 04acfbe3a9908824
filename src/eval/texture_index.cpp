#include "eval/texture_index.h"

#include <algorithm>
#include <cstring>

#include "core/diagnostic.h"
#include "core/file_util.h"

namespace mm {

namespace {

constexpr char kMagic[8] = {'m', 'm', 'i', 'd', 'x', '0', '0', '1'};

struct Writer {
  std::string out;
  template <class T>
  void pod(const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void str(const std::string& s) {
    pod(static_cast<uint64_t>(s.size()));
    out += s;
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod(static_cast<uint64_t>(v.size()));
    out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
};

struct Reader {
  const std::string& in;
  size_t at = 0;
  std::string file;
  [[noreturn]] void bad(const std::string& what) const {
    throw UserError(file, "",
                    "not a readable texture index (" + what +
                        "); rebuild it with "
                        "`multimat index build`");
  }
  template <class T>
  T pod() {
    if (at + sizeof(T) > in.size()) bad("truncated");
    T v;
    std::memcpy(&v, in.data() + at, sizeof v);
    at += sizeof v;
    return v;
  }
  uint64_t count(size_t element) {
    const uint64_t n = pod<uint64_t>();
    if (n > (in.size() - at) / std::max<size_t>(element, 1)) bad("a length past the end");
    return n;
  }
  std::string str() {
    const uint64_t n = count(1);
    std::string s = in.substr(at, n);
    at += n;
    return s;
  }
  template <class T>
  std::vector<T> vec() {
    const uint64_t n = count(sizeof(T));
    std::vector<T> v(n);
    std::memcpy(v.data(), in.data() + at, n * sizeof(T));
    at += n * sizeof(T);
    return v;
  }
};

}  // namespace

std::vector<std::pair<const IndexEntry*, TextureDistance>> TextureIndex::nearest(
    const TextureTarget& target, int k, const TextureWeights& weights) const {
  std::vector<std::pair<const IndexEntry*, TextureDistance>> all;
  for (const auto& e : entries) all.emplace_back(&e, texture_distance(target, e.features, weights));
  // Ties (identical looks) by name, so the order does not depend on the build.
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) {
    if (a.second.total != b.second.total) return a.second.total < b.second.total;
    return a.first->name < b.first->name;
  });
  if (static_cast<int>(all.size()) > k) all.resize(k);
  return all;
}

void save_index(const TextureIndex& index, const std::filesystem::path& file) {
  Writer w;
  w.out.append(kMagic, sizeof kMagic);
  w.pod(static_cast<int32_t>(index.size));
  w.pod(index.inputs_hash);
  w.pod(static_cast<uint64_t>(index.entries.size()));
  for (const auto& e : index.entries) {
    w.str(e.name);
    w.str(e.source);
    w.str(e.graph);
    const TextureFeatures& f = e.features;
    w.pod(static_cast<int32_t>(f.size));
    w.pod(static_cast<int32_t>(f.scales));
    w.vec(f.gram);
    w.vec(f.energy);
    w.vec(f.moments);
    w.vec(f.spectrum);
    w.vec(f.color);
    for (double m : f.mean_lab) w.pod(m);
    w.pod(f.fine_energy);
  }
  write_file_atomic(file, w.out);
}

TextureIndex load_index(const std::filesystem::path& file) {
  const std::string data = read_file(file);
  Reader r{data, 0, file.string()};
  if (data.size() < sizeof kMagic || std::memcmp(data.data(), kMagic, sizeof kMagic) != 0)
    r.bad("no index header, or another format version");
  r.at = sizeof kMagic;
  TextureIndex index;
  index.size = r.pod<int32_t>();
  index.inputs_hash = r.pod<uint64_t>();
  const uint64_t n = r.count(8);
  for (uint64_t i = 0; i < n; ++i) {
    IndexEntry e;
    e.name = r.str();
    e.source = r.str();
    e.graph = r.str();
    TextureFeatures& f = e.features;
    f.size = r.pod<int32_t>();
    f.scales = r.pod<int32_t>();
    f.gram = r.vec<double>();
    f.energy = r.vec<double>();
    f.moments = r.vec<double>();
    f.spectrum = r.vec<double>();
    f.color = r.vec<float>();
    for (double& m : f.mean_lab) m = r.pod<double>();
    f.fine_energy = r.pod<double>();
    if (f.size != index.size) r.bad("an entry of another analysis size");
    index.entries.push_back(std::move(e));
  }
  if (r.at != data.size()) r.bad("trailing bytes");
  return index;
}

}  // namespace mm
