#pragma once
// What one radreg-registrar process is (docs/operations.md): a whole registrar, shard I of N
// (--shard I/N), or the fusion node of N shards (--fuse N). Chosen once, here; main() only
// reads the command line.

#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "radreg/app/program.hpp"
#include "registrar_service_config.hpp"

namespace radreg::registrar {

struct ShardSpec {
  int index = 0;
  int count = 1;
};

// "I/N" with 1 <= N <= 256 and 0 <= I < N; nothing otherwise.
std::optional<ShardSpec> parse_shard(std::string_view text);

// A shard's config: the engine keeps shard `spec.index` of `spec.count`; its id and its
// checkpoint file get "-shardI" unless they were given on the command line.
void apply_shard(const ShardSpec& spec, bool id_given, bool checkpoint_given,
                 RegistrarServiceConfig& config);

// The Program for `config`: the fusion node when config.fuse_shards > 0, else a registrar
// (whole, or a shard when config.engine.shard_count > 0).
std::unique_ptr<app::Program> make_registrar_program(const RegistrarServiceConfig& config);

}  // namespace radreg::registrar
