// The store's public calls: argument checks shared by every implementation, the id generator,
// the token lookup, and open_repository's choice of implementation (repository.h).
#include "gallery/repository.h"

#include <algorithm>
#include <mutex>

#include "evo/asset.h"
#include "gallery/postgres_store.h"
#include "gallery/sqlite_store.h"
#include "gallery/token.h"
#include "io/readable_text.h"
#include "neat/random.h"

namespace neatfx::gallery {

struct Repository::IdSource {
    std::mutex mutex;
    Rng rng;
};

bool valid_gallery_id(std::string_view id) {
    return id.size() == 16 &&
           std::all_of(id.begin(), id.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

std::string title_problem(std::string_view title) {
    if (title.empty()) return "the title is empty";
    if (title.size() > kMaxTitleBytes) {
        return "the title is " + std::to_string(title.size()) + " bytes; at most " + std::to_string(kMaxTitleBytes);
    }
    for (size_t at = 0; at < title.size();) {
        const size_t n = io::utf8_sequence_length(title, at);
        if (n == 0) return "the title is not UTF-8 (byte " + std::to_string(at) + ")";
        const auto c = static_cast<unsigned char>(title[at]);
        if (n == 1 && (c < 0x20 || c == 0x7f)) return "the title holds a control character (byte " + std::to_string(at) + ")";
        at += n;
    }
    return "";
}

namespace {

void check_user_name(const std::string& name) {
    const bool printable = std::all_of(name.begin(), name.end(), [](char c) { return c > 0x20 && c < 0x7f; });
    if (name.empty() || name.size() > kMaxUserNameBytes || !printable) {
        throw StoreError(ErrorKind::BadInput, "a user name is 1.." + std::to_string(kMaxUserNameBytes) +
                                                  " printable ASCII characters without spaces");
    }
}

}  // namespace

Repository::Repository(std::optional<uint64_t> seed) : ids_(std::make_shared<IdSource>()) {
    ids_->rng.reseed(seed ? *seed : os_random_u64());
}

std::string Repository::new_id() {
    std::lock_guard lock(ids_->mutex);
    return evo::new_effect_id(ids_->rng);
}

std::string Repository::add_user(const std::string& name) {
    check_user_name(name);
    std::string token = new_token();
    do_add_token(name, token_hash(token));
    return token;
}

std::optional<std::string> Repository::user_for_token(std::string_view token) {
    if (token.empty() || token.size() > kMaxTokenBytes) return std::nullopt;
    const std::string hash = token_hash(token);
    std::optional<std::string> found;
    for (const auto& [name, stored] : do_token_candidates(hash)) {
        if (hashes_equal(hash, stored)) found = name;  // no early exit: every candidate is compared
    }
    return found;
}

EffectRecord Repository::publish(const Publication& p) {
    if (const std::string bad = title_problem(p.title); !bad.empty()) throw StoreError(ErrorKind::BadInput, bad);
    check_user_name(p.author);
    if (p.parents.size() > evo::kMaxParents) {
        throw StoreError(ErrorKind::BadInput, "at most " + std::to_string(evo::kMaxParents) + " parents");
    }
    for (size_t i = 0; i < p.parents.size(); ++i) {
        if (!valid_gallery_id(p.parents[i])) {
            throw StoreError(ErrorKind::BadInput, "parent \"" + io::readable_text(p.parents[i].substr(0, 64)) +
                                                      "\": not a gallery id (16 hex digits)");
        }
        if (std::find(p.parents.begin(), p.parents.begin() + static_cast<std::ptrdiff_t>(i), p.parents[i]) !=
            p.parents.begin() + static_cast<std::ptrdiff_t>(i)) {
            throw StoreError(ErrorKind::BadInput, "parent " + p.parents[i] + " is named twice");
        }
    }
    EffectRecord record;
    record.id = new_id();
    record.title = p.title;
    record.author = p.author;
    record.effect_class = p.effect_class;
    record.parents = p.parents;
    record.created = p.created;
    do_publish(record, p.file);
    return record;
}

std::optional<std::string> Repository::file(const std::string& id) {
    if (!valid_gallery_id(id)) return std::nullopt;
    return do_file(id);
}

std::optional<EffectRecord> Repository::record(const std::string& id) {
    if (!valid_gallery_id(id)) return std::nullopt;
    return do_record(id);
}

std::vector<EffectRecord> Repository::list(const ListQuery& query) {
    if (query.limit < 1 || query.limit > kMaxListLimit) {
        throw StoreError(ErrorKind::BadInput, "limit must be 1.." + std::to_string(kMaxListLimit));
    }
    if (query.offset < 0 || query.offset > kMaxListOffset) {
        throw StoreError(ErrorKind::BadInput, "offset must be 0.." + std::to_string(kMaxListOffset));
    }
    return do_list(query);
}

std::optional<std::vector<EffectRecord>> Repository::lineage(const std::string& id) {
    if (!record(id)) return std::nullopt;
    return do_lineage(id);
}

std::optional<std::vector<EffectRecord>> Repository::children(const std::string& id) {
    if (!record(id)) return std::nullopt;
    return do_children(id);
}

EffectRecord Repository::rate(const std::string& id, const std::string& user, int stars) {
    if (stars < 1 || stars > 5) throw StoreError(ErrorKind::BadInput, "a rating is 1..5 stars");
    if (!valid_gallery_id(id)) throw StoreError(ErrorKind::NotFound, "no such effect");
    check_user_name(user);
    do_rate(id, user, stars);
    auto rated = do_record(id);
    if (!rated) throw StoreError(ErrorKind::NotFound, "no such effect: " + id);
    return *rated;
}

std::unique_ptr<Repository> open_repository(const std::string& address, std::optional<uint64_t> id_seed) {
    if (address.starts_with("sqlite:")) return open_sqlite(address.substr(7), id_seed);
    if (address.starts_with("postgresql://") || address.starts_with("postgres://")) return open_postgres(address, id_seed);
    throw StoreError(ErrorKind::BadInput, "database \"" + io::readable_text(address) +
                                              "\": expected sqlite:PATH or postgresql://...");
}

}  // namespace neatfx::gallery
