#include <dlfcn.h>
#include <malloc.h>

#include <filesystem>
#include <mutex>
#include <stdexcept>

#include "resnet.hpp"
#include "legacy_archive.hpp"
#include "weight_file.hpp"

namespace fn::nets {

namespace {
struct VariantInfo {
  const char* name;
  int frame_channels;
  int frames;
  bool map;
};
constexpr VariantInfo kVariants[] = {
    {"rgb", 3, 1, false},      {"rgbd", 4, 1, false},      {"rgbd3", 4, 3, false},
    {"rgbd_mpm", 7, 1, true},  {"rgbd_mpm3", 7, 3, true},
};
const VariantInfo& variant_info(const std::string& v) {
  for (const auto& i : kVariants)
    if (v == i.name) return i;
  std::string names;
  for (const auto& i : kVariants) names += std::string(names.empty() ? "" : ", ") + i.name;
  throw std::invalid_argument("unknown input variant '" + v + "' (one of " + names + ")");
}
// torch::manual_seed is process-wide: initialising two nets at once would interleave their draws.
/// The current directory for a message; never throws (it may have been removed).
std::string current_directory() {
  std::error_code ec;
  const auto here = std::filesystem::current_path(ec);
  return ec ? std::string("(unknown)") : here.string();
}

std::mutex& seed_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

const std::vector<std::string>& variant_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& i : kVariants) v.push_back(i.name);
    return v;
  }();
  return names;
}
int variant_frame_channels(const std::string& v) { return variant_info(v).frame_channels; }
int variant_frames(const std::string& v) { return variant_info(v).frames; }
bool variant_has_map(const std::string& v) { return variant_info(v).map; }

int NetSpec::input_channels() const { return variant_frame_channels(variant) * variant_frames(variant); }

void NetSpec::check() const {
  if (kind != "waynet" && kind != "encoder" && kind != "bc")
    throw std::invalid_argument("kind must be waynet, encoder or bc, got '" + kind + "'");
  if ((kind == "bc") != (hidden > 0) || hidden > 4096)
    throw std::invalid_argument("a bc net needs a GRU state size in [1, 4096] and other kinds none, got " +
                                std::to_string(hidden));
  (void)variant_info(variant);
  if (width < 1 || width > 256) throw std::invalid_argument("width must be in [1, 256], got " + std::to_string(width));
  if (input_height < 16 || input_width < 16 || input_height > 2048 || input_width > 2048)
    throw std::invalid_argument("input size must be in [16, 2048] pixels, got " + std::to_string(input_width) + "x" +
                                std::to_string(input_height));
  if (outputs < 1 || outputs > 4096) throw std::invalid_argument("outputs must be in [1, 4096], got " + std::to_string(outputs));
  if (kind == "waynet" && outputs != 2) throw std::invalid_argument("a WayNet has 2 outputs (the click pixel)");
  if (bins_x < 0 || bins_y < 0 || (bins_x > 0) != (bins_y > 0) || bins_x * bins_y > 4096)
    throw std::invalid_argument("heatmap bins must both be positive (at most 4096 in all) or both 0, got " +
                                std::to_string(bins_x) + "x" + std::to_string(bins_y));
  if (heatmap() && kind != "waynet") throw std::invalid_argument("only a WayNet has a heatmap head");
}

Net::Net(const NetSpec& spec, std::uint64_t seed) : spec_(spec) {
  spec_.check();
  at::globalContext().setUserEnabledMkldnn(false);  // see set_torch_threads
  std::lock_guard<std::mutex> lock(seed_mutex());
  torch::manual_seed(seed);
  impl_ = std::make_unique<Impl>(spec_);
  impl_->model->eval();
}

Net::~Net() = default;

namespace {
nlohmann::json spec_meta(const NetSpec& s) {
  return {{"format", "feudalnav-net"}, {"kind", s.kind},       {"variant", s.variant}, {"width", s.width},
          {"input_height", s.input_height}, {"input_width", s.input_width}, {"outputs", s.outputs},
          {"bins_x", s.bins_x},   {"bins_y", s.bins_y},   {"hidden", s.hidden}};
}

/// The spec a weight file's meta describes; throws std::runtime_error naming the missing or mistyped field.
NetSpec spec_of(const nlohmann::json& meta) {
  if (meta.value("format", std::string()) != "feudalnav-net")
    throw std::runtime_error("it holds no network (meta.format is not \"feudalnav-net\"; a training checkpoint?)");
  auto text = [&](const char* key) {
    if (!meta.contains(key) || !meta[key].is_string()) throw std::runtime_error(std::string("its meta has no text '") + key + "'");
    return meta[key].get<std::string>();
  };
  auto number = [&](const char* key) {
    if (!meta.contains(key) || !meta[key].is_number_integer() || meta[key].get<std::int64_t>() < 0 ||
        meta[key].get<std::int64_t>() > 1 << 20)
      throw std::runtime_error(std::string("its meta has no whole number '") + key + "' in [0, 1048576]");
    return int(meta[key].get<std::int64_t>());
  };
  NetSpec spec;
  spec.kind = text("kind"), spec.variant = text("variant");
  spec.width = number("width"), spec.input_height = number("input_height"), spec.input_width = number("input_width");
  spec.outputs = number("outputs"), spec.bins_x = number("bins_x"), spec.bins_y = number("bins_y");
  spec.hidden = number("hidden");
  spec.check();
  return spec;
}
}  // namespace

void Net::save(const std::string& path) const {
  write_weight_file(path, spec_meta(spec_), module_state(*impl_->model));
}

std::shared_ptr<Net> Net::load(const std::string& path) {
  if (!std::filesystem::exists(path)) {
    // Graphs name models relative to where they are run from (the repository root for the bundled ones).
    const std::string where = std::filesystem::path(path).is_relative()
                                  ? " (relative to the current directory " + current_directory() +
                                        ": run from the repository root, or train one)"
                                  : " (train one, or name another file)";
    throw std::runtime_error("model file " + path + " does not exist" + where);
  }
  const WeightFile file = read_weight_file(path);  // names the file in its errors
  try {
    auto net = std::make_shared<Net>(spec_of(file.meta), 0);
    std::vector<std::string> used;
    load_module_state(*net->impl_->model, file, "", used);
    refuse_unused(file, used);
    net->impl_->model->eval();
    return net;
  } catch (const std::exception& e) {
    throw std::runtime_error("model file " + path + ": " + e.what());
  }
}

void Net::convert_legacy(const std::string& in, const std::string& out) {
  const WeightFile file = read_legacy_archive(in);
  try {
    Net net(spec_of(file.meta), 0);
    std::vector<std::string> used;
    load_module_state(*net.impl_->model, file, "", used);
    refuse_unused(file, used);
    net.save(out);
  } catch (const std::exception& e) {
    throw std::runtime_error("legacy model archive " + in + ": " + e.what());
  }
}

void Net::forward(const float* input, int batch, float* output) const {
  if (spec_.kind == "bc") throw std::logic_error("a bc net runs with its state: Net::step");
  torch::NoGradGuard no_grad;
  const torch::Tensor x = torch::from_blob(const_cast<float*>(input),
                                           {batch, spec_.input_channels(), spec_.input_height, spec_.input_width});
  const torch::Tensor y = impl_->outputs(x, spec_, true).contiguous();
  std::memcpy(output, y.data_ptr<float>(), sizeof(float) * std::size_t(batch) * std::size_t(spec_.outputs));
}

void Net::step(const float* input, float* hidden, float* scores) const {
  if (spec_.kind != "bc") throw std::logic_error("Net::step is for bc nets, not a " + spec_.kind);
  torch::NoGradGuard no_grad;
  const torch::Tensor x =
      torch::from_blob(const_cast<float*>(input), {1, spec_.input_channels(), spec_.input_height, spec_.input_width});
  const torch::Tensor h = torch::from_blob(hidden, {1, spec_.hidden}).clone();
  const torch::Tensor next = impl_->model->gru(impl_->model->forward_per_sample_exact(x), h).contiguous();
  const torch::Tensor s = impl_->model->policy(next).contiguous();
  std::memcpy(hidden, next.data_ptr<float>(), sizeof(float) * std::size_t(spec_.hidden));
  std::memcpy(scores, s.data_ptr<float>(), sizeof(float) * std::size_t(spec_.outputs));
}

void keep_freed_memory() {
  // libtorch frees and re-allocates every activation each pass; glibc returns
  // blocks above its mmap threshold to the kernel, so each pass page-faults
  // them in again (measured: 3x the time of a training step). Keep them.
  static std::once_flag once;
  std::call_once(once, [] {
    mallopt(M_MMAP_THRESHOLD, 1 << 30);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
  });
}

void set_torch_threads(int threads) {
  keep_freed_memory();
  torch::set_num_threads(std::max(1, threads));
  // oneDNN picks its convolution algorithm by batch size, so a sample's
  // numbers would depend on the batch it ran in; the native convolution
  // computes each sample alike.
  at::globalContext().setUserEnabledMkldnn(false);
  // OpenBLAS (Debian's libtorch BLAS when libopenblas is installed) keeps its own pool.
  using SetThreads = void (*)(int);
  if (auto f = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) f(std::max(1, threads));
}

}  // namespace fn::nets
