// The results store's schema, versioned, and its migrations: entry v of the list takes a store
// from version v to v + 1, in one transaction under the write lock, so that concurrent openers
// migrate once. docs/STORE.md describes the tables.
#pragma once

#include "store/connection.h"

namespace pbrcheck::store {

// The version this build reads and writes. 1: the benchmark history of issue 12 (`results`);
// 2: every command's runs (`runs`, `checks`), the history renamed `bench_results`.
inline constexpr int kStoreSchemaVersion = 2;

// The store's version: 0 for an empty database; InputError naming the store for a database that
// holds other tables or another format.
int schemaVersion(Connection& db);

// Migrates the store to kStoreSchemaVersion, or refuses (InputError naming the store) a store of
// a newer version or a database that is not a pbrcheck store. `sqlite`: also PRAGMA user_version,
// which older pbrcheck builds read.
void migrate(Connection& db, Backend backend);

}  // namespace pbrcheck::store
