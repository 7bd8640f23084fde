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
    if (t.count < 1 || t.index < 1 || t.index > t.count || a > b || b - a >= 1000000000000ULL) return std::nullopt;
    t.first_seed = a;
    t.last_seed = b;
    return t;
}

std::uint64_t shard_size(const ShardTag& t) {
    const std::uint64_t first = t.first_seed + static_cast<std::uint64_t>(t.index - 1);
    if (first > t.last_seed) return 0; // more shards than seeds: this one has none
    return (t.last_seed - first) / static_cast<std::uint64_t>(t.count) + 1;
}

std::vector<std::uint64_t> absent_seeds(const ShardTag& t, const std::set<std::uint64_t>& have, std::size_t most) {
    std::vector<std::uint64_t> out;
    const auto step = static_cast<std::uint64_t>(t.count);
    const std::uint64_t n = shard_size(t);
    std::uint64_t s = t.first_seed + static_cast<std::uint64_t>(t.index - 1);
    for (std::uint64_t k = 0; k < n && out.size() < most; ++k, s += step)
        if (!have.count(s)) out.push_back(s);
    return out;
}

bool note_seed(SweepMerge& m, const std::string& group, std::uint64_t seed, const std::string& file,
               const std::optional<ShardTag>& tag, std::size_t content) {
    if (std::find(m.files.begin(), m.files.end(), file) == m.files.end()) m.files.push_back(file);
    SweepMerge::Study* st = nullptr;
    if (tag) {
        st = &m.studies[{group, tag->first_seed, tag->last_seed, tag->count}];
        st->layout = *tag;
        st->files_of[tag->index].insert(file);
    }
    const auto [it, fresh] = m.file_of.emplace(std::pair{group, seed}, std::pair{file, content});
    if (!fresh) {
        auto& seen = it->second.second == content ? m.repeats : m.conflicts;
        seen[{group, it->second.first, file}].push_back(seed);
        return false;
    }
    if (st) st->seeds_of[tag->index].insert(seed);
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
        const std::uint64_t want = shard_size(t);
        if (want == 0) continue; // more shards than seeds: this one has none
        const std::string name = group + ": shard " + std::to_string(i) + "/" + std::to_string(t.count) + " of seeds " +
                                 std::to_string(t.first_seed) + "-" + std::to_string(t.last_seed);
        const auto got = st.seeds_of.find(i);
        if (got == st.seeds_of.end()) {
            out.push_back(name + " is missing (" + std::to_string(want) + " seeds: " + first_seeds(absent_seeds(t, {}, 6)) +
                          "): no line of it in " + joined(files));
            continue;
        }
        // A line tagged with shard I but another seed (written by hand) is not one of its seeds.
        const std::uint64_t first = t.first_seed + static_cast<std::uint64_t>(i - 1);
        const auto have = static_cast<std::uint64_t>(std::count_if(got->second.begin(), got->second.end(), [&](std::uint64_t s) {
            return s >= first && s <= t.last_seed && (s - first) % static_cast<std::uint64_t>(t.count) == 0;
        }));
        if (have >= want) continue;
        const auto& in = st.files_of.at(i);
        out.push_back(name + " has " + std::to_string(have) + " of its " + std::to_string(want) + " seeds (in " +
                      joined({in.begin(), in.end()}) + "; missing " + first_seeds(absent_seeds(t, got->second, 6)) +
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
    for (const auto& [key, seeds] : m.conflicts) {
        const auto& [group, first, again] = key;
        out.push_back(group + ": " + std::to_string(seeds.size()) + (seeds.size() == 1 ? " seed differs " : " seeds differ ") +
                      "between " + first + " and " + again + " (" + first_seeds(seeds) +
                      "): not the same mission (another duration, option or build?), not one study; counted once, from " +
                      first);
    }
    for (const auto& [key, st] : m.studies) shard_problems(std::get<0>(key), st, m.files, out);
    return out;
}

} // namespace forager::sim
