#include "validation/cli/merge_command.h"

#include "validation/cli/results_output.h"

#include <memory>

namespace wb::cli {

Subcommand add_merge_command(CLI::App& app) {
    struct Arguments {
        std::vector<std::string> inputs;
        ResultOutputs outputs;
    };
    auto args = std::make_shared<Arguments>();
    CLI::App* cmd = app.add_subcommand("merge", "Join shard results (`warpbench regress --json`) into one report");
    cmd->add_option("results", args->inputs, "result files of the shards")->required()->check(CLI::ExistingFile);
    add_output_options(*cmd, args->outputs);
    return {cmd, [args] {
                std::vector<regress::SuiteResult> shards;
                for (const std::string& input : args->inputs) shards.push_back(regress::read_results_json(input));
                return publish_results(regress::merge_results(shards), args->outputs);
            }};
}

}  // namespace wb::cli
