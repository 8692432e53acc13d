#pragma once
// Run-time selection: models register a factory under a name; a dictionary's `type` picks one.
//
// Usage:
//   struct EquationOfState { virtual ~EquationOfState() = default; ... };
//   using EosRegistry = op::Registry<EquationOfState, const op::Dictionary&>;
//   static const bool registered = EosRegistry::add<TaitEos>("tait");          // in TaitEos.cpp
//   auto eos = EosRegistry::select(dict.subDict("equationOfState"));           // reads `type`
// Unknown names give an error naming the file, line and key, with the sorted valid types and the nearest one.
#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/dictionary/Dictionary.hpp"

namespace op {

template <class Base, class... Args>
class Registry {
public:
    using Factory = std::function<std::unique_ptr<Base>(Args...)>;

    template <class Derived>
    static bool add(const std::string& name) {
        table()[name] = [](Args... args) { return std::make_unique<Derived>(std::forward<Args>(args)...); };
        return true;
    }
    static bool add(const std::string& name, Factory factory) {
        table()[name] = std::move(factory);
        return true;
    }

    static std::vector<std::string> names() {
        std::vector<std::string> result;
        for (const auto& [name, factory] : table()) result.push_back(name);
        return result;  // std::map keeps them sorted
    }
    static bool has(const std::string& name) { return table().count(name) > 0; }

    // Reads the word `key` (default "type") of dict and constructs that model from args.
    static std::unique_ptr<Base> select(const Dictionary& dict, const std::string& key, Args... args) {
        const std::string name = dict.getChoice(key, names());
        return table().at(name)(std::forward<Args>(args)...);
    }
    static std::unique_ptr<Base> create(const std::string& name, Args... args) {
        auto it = table().find(name);
        if (it == table().end()) throw InputError("unknown model '" + name + "'");
        return it->second(std::forward<Args>(args)...);
    }

private:
    static std::map<std::string, Factory>& table() {
        static std::map<std::string, Factory> instance;
        return instance;
    }
};

}  // namespace op
