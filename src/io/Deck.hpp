//! \brief YAML input decks: loading, command-line overrides, strict key-by-key reading.
//!
//! Each section is read through a SectionReader: each get() records the resolved
//! value (defaults included) into the deck's resolved tree, and finish() rejects keys nobody
//! read. The resolved tree is what run.yaml and each snapshot's /Parameters store.
#pragma once

#include "core/InputError.hpp"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace billow::io {

//! A loaded deck: the YAML tree, where it came from, and the resolved values read so far.
class Deck {
public:
    //! Reads `path`; throws InputError when it is missing or not valid YAML.
    static Deck fromFile(const std::string& path);
    //! Parses `text`, reporting errors against `name` (e.g. "<embedded default deck>").
    static Deck fromString(const std::string& text, const std::string& name);

    //! Applies `section.key=value` (nested keys with more dots); value is parsed as YAML.
    void applyOverride(const std::string& assignment);

    //! The file name used in messages.
    const std::string& name() const { return _name; }
    //! The deck as written (after overrides).
    const YAML::Node& root() const { return _root; }
    //! Every value read, defaults included, by section.
    YAML::Node& resolved() { return _resolved; }
    //! Every value read, defaults included, by section.
    const YAML::Node& resolved() const { return _resolved; }
    //! Records a value decided after reading (e.g. time.begin from the IC file's Time).
    void setResolved(const std::string& dotted_key, double value);
    //! The resolved deck as YAML text.
    std::string resolvedText() const;
    //! The resolved deck with one line per section (flow style), for the start-of-run log.
    std::string resolvedSummary() const;

    //! "file:line: " for a node, or "file: " when the node has no position.
    std::string where(const YAML::Node& node) const;
    //! Whether the dotted key (or a section above it) was set with --set.
    bool overridden(const std::string& dotted_key) const;

private:
    Deck(YAML::Node root, std::string name);
    YAML::Node _root;
    YAML::Node _resolved;
    std::string _name;
    std::vector<std::string> _overrides;
};

//! Reads one (possibly nested) section of a deck with full validation.
class SectionReader {
public:
    //! `path` is dotted, e.g. "scene" or "scene.initial_conditions"; a missing section reads as
    //! empty (all defaults) unless `required`.
    SectionReader(Deck& deck, const std::string& path, bool required = false);

    //! Whether the key is present.
    bool has(const std::string& key) const;
    //! Optional key with a default.
    template <class T>
    T get(const std::string& key, const T& fallback);
    //! Required key.
    template <class T>
    T require(const std::string& key);
    //! Optional key whose value must be one of `allowed`.
    std::string choice(const std::string& key, const std::string& fallback,
                       const std::vector<std::string>& allowed);
    //! Optional key whose value is one of the names of `names`; returns its enumerator.
    template <class E>
    E choice(const std::string& key, E fallback,
             std::initializer_list<std::pair<const char*, E>> names);
    //! A nested section reader (the key must map to a YAML map).
    SectionReader section(const std::string& key, bool required = false);

    //! Throws InputError naming `key` with `expected` (for range and consistency checks).
    [[noreturn]] void fail(const std::string& key, const std::string& expected) const;
    //! Rejects every key that was not read; call once all keys were read.
    void finish() const;

    //! The dotted path of this section.
    const std::string& path() const { return _path; }

private:
    template <class T>
    T convert(const std::string& key, const YAML::Node& node);
    void record(const std::string& key, const YAML::Node& value);

    Deck& _deck;
    std::string _path;
    YAML::Node _node;
    std::vector<std::string> _read;
};

template <class E>
E SectionReader::choice(const std::string& key, E fallback,
                        std::initializer_list<std::pair<const char*, E>> names) {
    std::vector<std::string> allowed;
    std::string fallback_name;
    for (const auto& [name, value] : names) {
        allowed.emplace_back(name);
        if (value == fallback)
            fallback_name = name;
    }
    const std::string chosen = choice(key, fallback_name, allowed);
    for (const auto& [name, value] : names)
        if (chosen == name)
            return value;
    return fallback;
}

//! Type names used in messages.
template <class T>
const char* typeName();

} // namespace billow::io
