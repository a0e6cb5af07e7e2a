// See plugin_loader.hpp.
#include "solvers/common/plugin_loader.hpp"

#include <dlfcn.h>
#include <elf.h>
#include <link.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace qsddre {
namespace {

std::vector<LoadedPlugin>& plugins() {
  static std::vector<LoadedPlugin> loaded;
  return loaded;
}

struct BuildIdSearch {
  ElfW(Addr) base = 0;
  std::string hex;
};

// The NT_GNU_BUILD_ID note of the loaded object whose load address is base.
int find_build_id(struct dl_phdr_info* info, std::size_t, void* data) {
  auto* search = static_cast<BuildIdSearch*>(data);
  if (info->dlpi_addr != search->base) return 0;
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& segment = info->dlpi_phdr[i];
    if (segment.p_type != PT_NOTE) continue;
    const auto* p = reinterpret_cast<const unsigned char*>(info->dlpi_addr + segment.p_vaddr);
    const auto* end = p + segment.p_memsz;
    while (p + sizeof(ElfW(Nhdr)) <= end) {
      const auto* note = reinterpret_cast<const ElfW(Nhdr)*>(p);
      const unsigned char* name = p + sizeof(ElfW(Nhdr));
      const unsigned char* desc = name + ((note->n_namesz + 3) & ~3u);
      if (note->n_type == NT_GNU_BUILD_ID && note->n_namesz == 4 && std::memcmp(name, "GNU", 4) == 0) {
        static const char* digits = "0123456789abcdef";
        for (unsigned k = 0; k < note->n_descsz; ++k) {
          search->hex += digits[desc[k] >> 4];
          search->hex += digits[desc[k] & 15];
        }
        return 1;
      }
      p = desc + ((note->n_descsz + 3) & ~3u);
    }
  }
  return 1;
}

std::string build_id(void* handle) {
  struct link_map* map = nullptr;
  if (dlinfo(handle, RTLD_DI_LINKMAP, &map) != 0 || map == nullptr) return {};
  BuildIdSearch search;
  search.base = map->l_addr;
  dl_iterate_phdr(find_build_id, &search);
  return search.hex;
}

}  // namespace

std::vector<std::string> environment_plugin_paths() {
  std::vector<std::string> out;
  const char* value = std::getenv("QSDDRE_PLUGIN_PATH");
  if (value == nullptr) return out;
  std::string_view rest = value;
  while (!rest.empty()) {
    const std::size_t colon = rest.find(':');
    const std::string entry(rest.substr(0, colon));
    rest = colon == std::string_view::npos ? std::string_view() : rest.substr(colon + 1);
    if (entry.empty()) continue;
    std::error_code ec;
    if (std::filesystem::is_directory(entry, ec)) {
      std::vector<std::string> libraries;
      for (const auto& file : std::filesystem::directory_iterator(entry, ec))
        if (file.path().extension() == ".so") libraries.push_back(file.path().string());
      std::sort(libraries.begin(), libraries.end());
      out.insert(out.end(), libraries.begin(), libraries.end());
    } else {
      out.push_back(entry);
    }
  }
  return out;
}

const LoadedPlugin& load_plugin(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw PluginError("plugin " + path + ": no such file (a shared library built with qsddre_add_plugin)");
  const std::string file = std::filesystem::canonical(path, ec).string();
  for (const auto& p : plugins())
    if (p.file == file) return p;
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (handle == nullptr) throw PluginError("plugin " + path + ": cannot be loaded: " + dlerror());
  using NameFunction = const char* (*)();
  using RegisterFunction = void (*)();
  auto name = reinterpret_cast<NameFunction>(dlsym(handle, "qsddre_plugin_name"));
  auto register_plugin = reinterpret_cast<RegisterFunction>(dlsym(handle, "qsddre_plugin_register"));
  if (name == nullptr || register_plugin == nullptr)
    throw PluginError("--plugin " + path +
                      ": not a qsddre plugin (no QSDDRE_PLUGIN block: qsddre_plugin_name / qsddre_plugin_register)");
  try {
    register_plugin();
  } catch (const std::exception& e) {
    throw PluginError("plugin " + path + ": registration failed: " + e.what());
  }
  plugins().push_back({name(), file, build_id(handle)});
  return plugins().back();
}

const std::vector<LoadedPlugin>& loaded_plugins() {
  return plugins();
}

}  // namespace qsddre
