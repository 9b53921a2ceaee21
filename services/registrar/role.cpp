#include "role.hpp"

#include <charconv>
#include <system_error>

#include "fusion_service.hpp"
#include "registrar_service.hpp"

namespace radreg::registrar {
namespace {

std::optional<int> whole_number(std::string_view text) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

}  // namespace

std::optional<ShardSpec> parse_shard(std::string_view text) {
  const auto slash = text.find('/');
  if (slash == std::string_view::npos) return std::nullopt;
  const auto index = whole_number(text.substr(0, slash));
  const auto count = whole_number(text.substr(slash + 1));
  if (!index || !count || *count < 1 || *count > 256 || *index < 0 || *index >= *count)
    return std::nullopt;
  return ShardSpec{*index, *count};
}

void apply_shard(const ShardSpec& spec, bool id_given, bool checkpoint_given,
                 RegistrarServiceConfig& config) {
  config.engine.shard_index = spec.index;
  config.engine.shard_count = spec.count;
  const std::string suffix = "-shard" + std::to_string(spec.index);
  if (!id_given) config.id += suffix;
  if (!checkpoint_given && !config.checkpoint_file.empty()) config.checkpoint_file += suffix;
}

std::unique_ptr<app::Program> make_registrar_program(const RegistrarServiceConfig& config) {
  if (config.fuse_shards > 0) return std::make_unique<FusionService>(config);
  return std::make_unique<RegistrarService>(config);
}

}  // namespace radreg::registrar
