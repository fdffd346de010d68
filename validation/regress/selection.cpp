#include "validation/regress/selection.h"

#include <regex>

namespace wb::regress {

Shard parse_shard(const std::string& text) {
    Shard shard;
    char slash = 0, rest = 0;
    const int read = std::sscanf(text.c_str(), "%d%c%d%c", &shard.index, &slash, &shard.count, &rest);
    if (read != 3 || slash != '/' || shard.count < 1 || shard.index < 1 || shard.index > shard.count)
        throw InputError(fmt::format("--shard expects K/N with 1 <= K <= N, got '{}'", text));
    return shard;
}

std::vector<SuiteCase> select_cases(const Suite& suite, const Shard& shard, const std::string& only) {
    std::regex pattern;
    try {
        pattern = std::regex(only.empty() ? std::string(".*") : only, std::regex::ECMAScript);
    } catch (const std::regex_error& e) {
        throw InputError(fmt::format("--only '{}' is not a valid regular expression: {}", only, e.what()));
    }
    std::vector<SuiteCase> selected;
    for (size_t i = 0; i < suite.cases.size(); ++i)
        if (int(i % size_t(shard.count)) == shard.index - 1 && std::regex_search(suite.cases[i].name, pattern))
            selected.push_back(suite.cases[i]);
    return selected;
}

}  // namespace wb::regress
