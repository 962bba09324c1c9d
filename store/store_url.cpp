#include "store/store_url.h"

#include "io/error.h"

namespace pbrcheck::store {
namespace {

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

// postgresql://user:secret@host/db -> postgresql://user:***@host/db: the userinfo is what lies
// between the scheme's "//" and the first "@" before any "/".
std::string hidePassword(const std::string& url) {
  const size_t start = url.find("//") + 2;
  const size_t slash = url.find('/', start);
  const size_t at = url.rfind('@', slash == std::string::npos ? std::string::npos : slash);
  if (at == std::string::npos || at < start) return url;
  const size_t colon = url.find(':', start);
  if (colon == std::string::npos || colon > at) return url;
  return url.substr(0, colon + 1) + "***" + url.substr(at);
}

}  // namespace

StoreUrl parseStoreUrl(const std::string& url, const std::string& option) {
  if (startsWith(url, "sqlite:")) {
    std::string path = url.substr(7);
    if (path.empty()) throw InputError(option + " " + url + ": no path after sqlite:");
    return {Backend::sqlite, path, path};
  }
  if (startsWith(url, "postgresql://") || startsWith(url, "postgres://")) {
    const std::string shown = hidePassword(url);
    // No connection may wait forever on a silent host: libpq's connect_timeout, unless given.
    std::string target = url;
    if (url.find("connect_timeout=") == std::string::npos)
      target +=
          (url.find('?') == std::string::npos ? "?" : "&") + std::string("connect_timeout=10");
    return {Backend::postgresql, target, shown};
  }
  throw InputError(option + " " + url +
                   ": unknown kind of store; use sqlite:PATH or postgresql://USER@HOST:PORT/DB");
}

}  // namespace pbrcheck::store
