// seasweep merge SHARD... --out FILE [--virtual]
#include <iostream>
#include <memory>

#include "apps/seasweep/commands.hpp"
#include "io/store/merge.hpp"

namespace seasweep::apps {

void add_merge_command(CLI::App& app) {
  struct Options {
    std::vector<std::string> shards;
    std::string out;
    bool virtual_master = false;
    bool overwrite = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "Merge shard stores of one config into one store (checks every condition is present once)");
  cmd->add_option("shards", o->shards, "Shard stores")->required();
  cmd->add_option("-o,--out", o->out, "Merged store")->required();
  cmd->add_flag("--virtual", o->virtual_master,
                "Write an HDF5 virtual-dataset master that refers to the shards instead of copying");
  cmd->add_flag("--overwrite", o->overwrite, "Replace an existing output file");
  cmd->footer("Example:\n  seasweep merge big.shard-1.h5 big.shard-2.h5 big.shard-3.h5 --out big.h5");
  cmd->callback([o] {
    const io::MergeResult r = io::merge_stores(
        o->shards, o->out, o->virtual_master ? io::MergeMode::virtual_master : io::MergeMode::materialised,
        o->overwrite);
    std::cerr << "merged " << r.conditions << " conditions from " << o->shards.size() << " shards into "
              << o->out << "\n";
  });
}

}  // namespace seasweep::apps
