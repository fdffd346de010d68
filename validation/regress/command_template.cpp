#include "validation/regress/command_template.h"

#include "renderer/core/log.h"

#include <algorithm>
#include <set>

namespace wb::regress {

namespace {

const std::set<std::string> Placeholders{"scene", "out", "spp", "seed", "threads", "width", "height"};

// POSIX shell word splitting without expansions.
std::vector<std::string> split_words(const std::string& text) {
    std::vector<std::string> words;
    std::string word;
    bool in_word = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == ' ' || c == '\t' || c == '\n') {
            if (in_word) words.push_back(word);
            word.clear();
            in_word = false;
            continue;
        }
        in_word = true;
        if (c == '\\' && i + 1 < text.size()) {
            word += text[++i];
        } else if (c == '\'' || c == '"') {
            const size_t end = text.find(c, i + 1);
            if (end == std::string::npos)
                throw InputError(fmt::format("renderer command '{}': unbalanced {} quote", text, c == '\'' ? "single" : "double"));
            word += text.substr(i + 1, end - i - 1);
            i = end;
        } else {
            word += c;
        }
    }
    if (in_word) words.push_back(word);
    return words;
}

// Calls `on_placeholder(name)` for each {name} of `word` and returns the word
// with each replaced by what it returns.
template <typename F>
std::string substitute(const std::string& word, const std::string& text, F&& on_placeholder) {
    std::string out;
    for (size_t i = 0; i < word.size(); ++i) {
        if (word.compare(i, 2, "{{") == 0 || word.compare(i, 2, "}}") == 0) {
            out += word[i++];
        } else if (word[i] == '{') {
            const size_t end = word.find('}', i);
            const std::string name = end == std::string::npos ? "" : word.substr(i + 1, end - i - 1);
            if (!Placeholders.count(name))
                throw InputError(fmt::format("renderer command '{}': unknown placeholder '{}' (known: {{scene}} {{out}} "
                                             "{{spp}} {{seed}} {{threads}} {{width}} {{height}})",
                                             text, word.substr(i, end == std::string::npos ? std::string::npos : end - i + 1)));
            out += on_placeholder(name);
            i = end;
        } else {
            out += word[i];
        }
    }
    return out;
}

}  // namespace

CommandTemplate::CommandTemplate(std::string text, bool requires_out) : text_(std::move(text)), words_(split_words(text_)) {
    if (words_.empty()) throw InputError("the renderer command is empty");
    bool has_out = false;
    for (const std::string& w : words_)
        substitute(w, text_, [&](const std::string& name) {
            has_out |= name == "out";
            return std::string();
        });
    if (requires_out && !has_out)
        throw InputError(fmt::format("renderer command '{}' has no {{out}}: where should the renderer write its EXR?", text_));
}

std::vector<std::string> CommandTemplate::expand(const TemplateValues& v) const {
    std::vector<std::string> argv;
    for (const std::string& w : words_)
        argv.push_back(substitute(w, text_, [&](const std::string& name) -> std::string {
            if (name == "scene") return v.scene;
            if (name == "out") return v.out;
            if (name == "spp") return std::to_string(v.spp);
            if (name == "seed") return std::to_string(v.seed);
            if (name == "threads") return std::to_string(v.threads);
            if (name == "width") return std::to_string(v.width);
            return std::to_string(v.height);
        }));
    return argv;
}

std::string shell_line(const std::vector<std::string>& argv) {
    std::string line;
    for (const std::string& a : argv) {
        const bool plain = !a.empty() && std::all_of(a.begin(), a.end(), [](char c) {
            return std::isalnum(static_cast<unsigned char>(c)) || std::string("-_./=:,+@%").find(c) != std::string::npos;
        });
        std::string quoted = "'";
        for (char c : a) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
        line += (line.empty() ? "" : " ") + (plain ? a : quoted + "'");
    }
    return line;
}

}  // namespace wb::regress
