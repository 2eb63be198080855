// `neatfx validate FILE...`: "FILE: ok" or "FILE: <error>" per file; exit 0 when all are valid,
// 1 when any is not (2 for usage errors, from main).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "io/effect_file.h"

namespace neatfx::cli {

namespace {

int run_validate(const std::vector<std::string>& files) {
    int rc = 0;
    for (const auto& f : files) {
        try {
            (void)io::load_effect(f);
            std::printf("%s: ok\n", f.c_str());
        } catch (const io::EffectFileError& e) {
            std::printf("%s\n", e.what());  // load_effect's message begins with "FILE: "
            rc = 1;
        }
    }
    return rc;
}

}  // namespace

void register_validate(CLI::App& app) {
    auto files = std::make_shared<std::vector<std::string>>();
    auto* cmd = app.add_subcommand("validate", "Check effect files; exit 0 only if all are valid");
    cmd->add_option("files", *files, "Effect files (.neatfx)")->required();
    cmd->callback([files] { throw CLI::RuntimeError(run_validate(*files)); });
}

}  // namespace neatfx::cli
