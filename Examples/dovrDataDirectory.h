/**
 * Where the fetched volumes live (scripts/fetch-data.sh): $DOVR_DATA_DIR, else
 * $XDG_CACHE_HOME/dovr, else $HOME/.cache/dovr; a relative path is taken from
 * the current folder. The one C++ copy of scripts/common.sh's dovr_data_dir,
 * shared by dovr-render, the tests and the benchmarks; header-only so that the
 * tests need no library for it. Testing/CLI/TestDataDirectory.sh checks that
 * both agree.
 */

#ifndef dovrDataDirectory_h
#define dovrDataDirectory_h

#include <cstdlib>
#include <filesystem>
#include <string>

namespace dovr
{

/** The data folder, or "" when none of DOVR_DATA_DIR, XDG_CACHE_HOME, HOME is set. */
inline std::string DataDirectory()
{
  auto absolute = [](const std::string& path)
  {
    if (!path.empty() && path[0] == '/')
    {
      return path;
    }
    std::error_code ec;
    const std::filesystem::path cwd = std::filesystem::current_path(ec);
    return ec ? path : cwd.string() + "/" + path;
  };
  auto get = [](const char* name)
  {
    const char* value = std::getenv(name);
    return std::string(value ? value : "");
  };
  if (const std::string dir = get("DOVR_DATA_DIR"); !dir.empty())
  {
    return absolute(dir);
  }
  if (const std::string xdg = get("XDG_CACHE_HOME"); !xdg.empty())
  {
    return absolute(xdg + "/dovr");
  }
  if (const std::string home = get("HOME"); !home.empty())
  {
    return absolute(home + "/.cache/dovr");
  }
  return std::string();
}

} // namespace dovr

#endif
