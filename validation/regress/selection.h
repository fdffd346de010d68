// Which cases of a suite one run executes: --only REGEX and --shard K/N.
#pragma once

#include "validation/regress/suite.h"

#include <string>
#include <vector>

namespace wb::regress {

// Shard K of N (1 <= K <= N) holds the cases at positions i with
// i % N == K - 1 in suite order: deterministic, and every case is in
// exactly one shard.
struct Shard {
    int index = 1, count = 1;
};

// Parses "K/N"; throws InputError otherwise.
Shard parse_shard(const std::string& text);

// The cases of the shard whose names match `only` (ECMAScript regex,
// searched; empty matches all), in suite order. Throws InputError for a bad
// regex.
std::vector<SuiteCase> select_cases(const Suite& suite, const Shard& shard, const std::string& only);

}  // namespace wb::regress
