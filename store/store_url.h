// The name of a results store, as given to --store: `sqlite:PATH` (an SQLite file,
// https://sqlite.org) or a PostgreSQL connection URI,
// `postgresql://[user[:password]@]host[:port]/db`
// (https://www.postgresql.org/docs/15/libpq-connect.html#LIBPQ-CONNSTRING). Messages name a store
// by `shown`: the URL with any password replaced by "***".
#pragma once

#include <string>

namespace pbrcheck::store {

enum class Backend { sqlite, postgresql };

struct StoreUrl {
  Backend backend = Backend::sqlite;
  std::string target;  // the SQLite file, or the URI handed to libpq
  std::string shown;   // for messages: the URL, its password hidden
};

// InputError naming `option` (e.g. "--store") and the URL for an unknown scheme or an empty path.
StoreUrl parseStoreUrl(const std::string& url, const std::string& option = "--store");

}  // namespace pbrcheck::store
