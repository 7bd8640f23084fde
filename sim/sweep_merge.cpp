#include "sim/sweep_merge.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace forager::sim {

std::optional<ShardTag> parse_shard_tag(const std::string& shard, const std::string& seeds) {
    ShardTag t;
    unsigned long long a = 0, b = 0;
    char end = 0;
    if (std::sscanf(shard.c_str(), "%d/%d%c", &t.index, &t.count, &end) != 2) return std::nullopt;
    if (std::sscanf(seeds.c_str(), "%llu-%llu%c", &a, &b, &end) != 2) return std::nullopt;
    if (t.count < 1 || t.index < 1 || t.index > t.count || a > b) return std::nullopt;
    t.first_seed = a;
    t.last_seed = b;
    return t;
}

std::vector<std::uint64_t> shard_seeds(const ShardTag& t) {
    std::vector<std::uint64_t> out;
    for (std::uint64_t s = t.first_seed + static_cast<std::uint64_t>(t.index - 1); s <= t.last_seed;
         s += static_cast<std::uint64_t>(t.count))
        out.push_back(s);
    return out;
}

bool note_seed(SweepMerge& m, const std::string& group, std::uint64_t seed, const std::string& file,
               const std::optional<ShardTag>& tag) {
    if (std::find(m.files.begin(), m.files.end(), file) == m.files.end()) m.files.push_back(file);
    if (tag) {
        auto& st = m.studies[{group, tag->first_seed, tag->last_seed, tag->count}];
        st.layout = *tag;
        st.files_of[tag->index].insert(file);
    }
    const auto [it, fresh] = m.file_of.emplace(std::pair{group, seed}, file);
    if (!fresh) {
        m.repeats[{group, it->second, file}].push_back(seed);
        return false;
    }
    if (tag) m.studies[{group, tag->first_seed, tag->last_seed, tag->count}].seeds_of[tag->index].insert(seed);
    return true;
}

namespace {
// "3, 7, 11, 15, 19, ..." : the first few of a list.
template <typename Seeds> std::string first_seeds(const Seeds& seeds) {
    std::ostringstream o;
    int k = 0;
    for (const auto s : seeds) {
        if (k++ == 5) {
            o << ", ...";
            break;
        }
        o << (k > 1 ? ", " : "") << s;
    }
    return o.str();
}

std::string joined(const std::vector<std::string>& files) {
    std::string s;
    for (const auto& f : files) s += (s.empty() ? "" : ", ") + f;
    return s;
}

// The shards of one study with no line at all, or not all of their seeds.
void shard_problems(const std::string& group, const SweepMerge::Study& st, const std::vector<std::string>& files,
                    std::vector<std::string>& out) {
    for (int i = 1; i <= st.layout.count; ++i) {
        ShardTag t = st.layout;
        t.index = i;
        const std::vector<std::uint64_t> want = shard_seeds(t);
        if (want.empty()) continue; // more shards than seeds: this one has none
        const std::string name = group + ": shard " + std::to_string(i) + "/" + std::to_string(t.count) + " of seeds " +
                                 std::to_string(t.first_seed) + "-" + std::to_string(t.last_seed);
        const auto got = st.seeds_of.find(i);
        if (got == st.seeds_of.end()) {
            out.push_back(name + " is missing (" + std::to_string(want.size()) + " seeds: " + first_seeds(want) +
                          "): no line of it in " + joined(files));
            continue;
        }
        std::vector<std::uint64_t> absent;
        for (const auto s : want)
            if (!got->second.count(s)) absent.push_back(s);
        if (absent.empty()) continue;
        const auto& in = st.files_of.at(i);
        out.push_back(name + " has " + std::to_string(want.size() - absent.size()) + " of its " + std::to_string(want.size()) +
                      " seeds (in " + joined({in.begin(), in.end()}) + "; missing " + first_seeds(absent) +
                      "): run it again to resume");
    }
}
} // namespace

std::vector<std::string> merge_problems(const SweepMerge& m) {
    std::vector<std::string> out;
    for (const auto& [key, seeds] : m.repeats) {
        const auto& [group, first, again] = key;
        const std::string where = first == again ? "twice in " + first : "in both " + first + " and " + again;
        out.push_back(group + ": " + std::to_string(seeds.size()) + (seeds.size() == 1 ? " seed " : " seeds ") + where + " (" +
                      first_seeds(seeds) + "): counted once, from " + first);
    }
    for (const auto& [key, st] : m.studies) shard_problems(std::get<0>(key), st, m.files, out);
    return out;
}

} // namespace forager::sim
