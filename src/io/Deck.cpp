//! \brief Deck loading, overrides and the strict section reader.
#include "io/Deck.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace billow::io {

namespace {

std::vector<std::string> splitDots(const std::string& path) {
    std::vector<std::string> parts;
    std::stringstream ss(path);
    std::string part;
    while (std::getline(ss, part, '.'))
        parts.push_back(part);
    return parts;
}

// yaml-cpp's Node assignment writes through to the referenced node; reset() rebinds instead.
// Creates missing maps on the way (used for the resolved tree).
YAML::Node descendCreating(YAML::Node node, const std::vector<std::string>& parts) {
    for (const auto& p : parts) {
        YAML::Node child = node[p];
        node.reset(child);
    }
    return node;
}

// Read-only descent: an undefined node when any part is missing or not a map.
YAML::Node descendExisting(const YAML::Node& root, const std::vector<std::string>& parts) {
    YAML::Node node;
    node.reset(root);
    for (const auto& p : parts) {
        if (!node.IsMap())
            return YAML::Node(YAML::NodeType::Undefined);
        const YAML::Node& parent = node;
        const YAML::Node child = parent[p];
        if (!child)
            return YAML::Node(YAML::NodeType::Undefined);
        node.reset(child);
    }
    return node;
}

// Shortest text that reads back as the same double, so run.yaml shows 0.15, not 0.1499...
std::string shortest(double value) {
    char text[32];
    for (int precision = 6; precision <= 17; ++precision) {
        std::snprintf(text, sizeof(text), "%.*g", precision, value);
        if (std::strtod(text, nullptr) == value)
            break;
    }
    return text;
}

template <class T>
YAML::Node resolvedNode(const T& value) {
    if constexpr (std::is_same_v<T, double>) {
        return YAML::Node(shortest(value));
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
        YAML::Node seq(YAML::NodeType::Sequence);
        for (double v : value)
            seq.push_back(shortest(v));
        return seq;
    } else {
        return YAML::Node(value);
    }
}

std::string joinAllowed(const std::vector<std::string>& allowed) {
    std::string s;
    for (const auto& a : allowed)
        s += (s.empty() ? "" : " | ") + a;
    return s;
}

} // namespace

template <>
const char* typeName<double>() {
    return "a number";
}
template <>
const char* typeName<int>() {
    return "an integer";
}
template <>
const char* typeName<bool>() {
    return "true or false";
}
template <>
const char* typeName<std::string>() {
    return "a string";
}
template <>
const char* typeName<std::vector<double>>() {
    return "a list of numbers";
}

Deck::Deck(YAML::Node root, std::string name) : _root(root), _name(std::move(name)) {
    _resolved = YAML::Node(YAML::NodeType::Map);
}

Deck Deck::fromFile(const std::string& path) {
    std::ifstream in(path);
    if (!in)
        throw InputError(path + ": cannot open the deck file");
    std::stringstream text;
    text << in.rdbuf();
    return fromString(text.str(), path);
}

Deck Deck::fromString(const std::string& text, const std::string& name) {
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw InputError(name + ":" + std::to_string(e.mark.line + 1) +
                         ": not valid YAML: " + e.msg);
    }
    if (root.IsNull())
        root = YAML::Node(YAML::NodeType::Map);
    if (!root.IsMap())
        throw InputError(name + ": expected a YAML map of sections (scene, hydro, time, output)");
    return Deck(root, name);
}

void Deck::applyOverride(const std::string& assignment) {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
        throw InputError("--set " + assignment + ": expected section.key=value");
    const auto parts = splitDots(assignment.substr(0, eq));
    if (parts.size() < 2)
        throw InputError("--set " + assignment + ": expected section.key=value");
    YAML::Node value;
    try {
        value = YAML::Load(assignment.substr(eq + 1));
    } catch (const YAML::Exception& e) {
        throw InputError("--set " + assignment + ": value is not valid YAML: " + e.msg);
    }
    YAML::Node parent = _root;
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
        YAML::Node child = parent[parts[k]];
        if (child && !child.IsMap())
            throw InputError("--set " + assignment + ": '" + parts[k] + "' is not a section");
        parent.reset(child);
    }
    parent[parts.back()] = value;
    _overrides.push_back(assignment.substr(0, eq));
}

void Deck::setResolved(const std::string& dotted_key, double value) {
    auto parts = splitDots(dotted_key);
    const std::string key = parts.back();
    parts.pop_back();
    YAML::Node target = descendCreating(_resolved, parts);
    target[key] = resolvedNode(value);
}

bool Deck::overridden(const std::string& dotted_key) const {
    for (const auto& o : _overrides)
        if (dotted_key == o || dotted_key.rfind(o + ".", 0) == 0)
            return true;
    return false;
}

std::string Deck::resolvedText() const {
    YAML::Emitter out;
    out.SetSeqFormat(YAML::Flow);
    out << _resolved;
    return std::string(out.c_str()) + "\n";
}

std::string Deck::resolvedSummary() const {
    std::string text;
    for (const auto& section : _resolved) {
        YAML::Emitter out;
        out << YAML::Flow << section.second;
        text += section.first.as<std::string>() + ": " + out.c_str() + "\n";
    }
    return text;
}

std::string Deck::where(const YAML::Node& node) const {
    if (node && node.Mark().line >= 0)
        return _name + ":" + std::to_string(node.Mark().line + 1) + ": ";
    return _name + ": ";
}

SectionReader::SectionReader(Deck& deck, const std::string& path, bool required)
    : _deck(deck), _path(path) {
    const auto parts = splitDots(path);
    YAML::Node node = descendExisting(deck.root(), parts);
    if (!node || node.IsNull()) {
        if (required)
            throw InputError(deck.name() + ": missing required section '" + path + "'");
        _node = YAML::Node(YAML::NodeType::Map);
        return;
    }
    if (!node.IsMap())
        throw InputError(deck.where(node) + "'" + path + "' must be a map of keys");
    _node = node;
}

bool SectionReader::has(const std::string& key) const {
    const YAML::Node& node = _node;
    return static_cast<bool>(node[key]);
}

void SectionReader::fail(const std::string& key, const std::string& expected) const {
    const YAML::Node& node = _node;
    const YAML::Node value = node[key];
    const std::string dotted = _path + "." + key;
    // A value from --set has no line in the file: name the option instead.
    const std::string where = _deck.overridden(dotted) ? _deck.name() + ": --set " + dotted + ": "
                                                       : _deck.where(value ? value : _node);
    throw InputError(where + "key '" + dotted + "': expected " + expected);
}

template <class T>
T SectionReader::convert(const std::string& key, const YAML::Node& node) {
    T value{};
    bool ok = true;
    try {
        if constexpr (std::is_same_v<T, std::vector<double>>) {
            ok = node.IsSequence();
            if (ok)
                value = node.as<std::vector<double>>();
        } else {
            ok = node.IsScalar();
            if (ok)
                value = node.as<T>();
        }
    } catch (const YAML::Exception&) {
        ok = false;
    }
    if constexpr (std::is_same_v<T, double>)
        ok = ok && std::isfinite(value);
    if constexpr (std::is_same_v<T, std::vector<double>>)
        for (double v : value)
            ok = ok && std::isfinite(v);
    if (!ok) {
        std::ostringstream got;
        got << node;
        fail(key, std::string(typeName<T>()) + ", got '" + got.str() + "'");
    }
    return value;
}

void SectionReader::record(const std::string& key, const YAML::Node& value) {
    _read.push_back(key);
    YAML::Node target = descendCreating(_deck.resolved(), splitDots(_path));
    target[key] = value;
}

template <class T>
T SectionReader::get(const std::string& key, const T& fallback) {
    const YAML::Node& section = _node;
    const YAML::Node node = section[key];
    const T value = node ? convert<T>(key, node) : fallback;
    record(key, resolvedNode(value));
    return value;
}

template <class T>
T SectionReader::require(const std::string& key) {
    if (!has(key))
        throw InputError(_deck.where(_node) + "missing required key '" + _path + "." + key + "' (" +
                         typeName<T>() + ")");
    return get<T>(key, T{});
}

std::string SectionReader::choice(const std::string& key, const std::string& fallback,
                                  const std::vector<std::string>& allowed) {
    const std::string value = get<std::string>(key, fallback);
    for (const auto& a : allowed)
        if (a == value)
            return value;
    fail(key, "one of " + joinAllowed(allowed) + ", got '" + value + "'");
}

SectionReader SectionReader::section(const std::string& key, bool required) {
    _read.push_back(key);
    return SectionReader(_deck, _path + "." + key, required);
}

void SectionReader::finish() const {
    std::vector<std::string> seen;
    for (const auto& entry : _node) {
        if (!entry.first.IsScalar())
            throw InputError(_deck.where(entry.first) + "keys of '" + _path +
                             "' must be plain names");
        const std::string key = entry.first.as<std::string>();
        if (std::find(seen.begin(), seen.end(), key) != seen.end())
            throw InputError(_deck.where(entry.first) + "key '" + _path + "." + key +
                             "' appears twice");
        seen.push_back(key);
        if (std::find(_read.begin(), _read.end(), key) == _read.end())
            throw InputError(_deck.where(entry.first) + "unknown key '" + _path + "." + key +
                             "'; allowed here: " + joinAllowed(_read));
    }
}

template double SectionReader::get(const std::string&, const double&);
template int SectionReader::get(const std::string&, const int&);
template bool SectionReader::get(const std::string&, const bool&);
template std::string SectionReader::get(const std::string&, const std::string&);
template std::vector<double> SectionReader::get(const std::string&, const std::vector<double>&);
template double SectionReader::require(const std::string&);
template int SectionReader::require(const std::string&);
template std::string SectionReader::require(const std::string&);
template std::vector<double> SectionReader::require(const std::string&);

} // namespace billow::io
