#pragma once
/// \file
/// From a controller file to the recipe of its task, for any list of recipes: the one dispatch
/// behind evaluate and the parameter searches (a controller of a task the list does not know
/// is refused with the list of those it knows). Every controller file a program reads is read
/// here, its memory checked first (io/memory.h, docs/RELIABILITY.md#memory).

#include <sys/stat.h>

#include <nlohmann/json.hpp>
#include <string>

#include "rrl/io/controller.h"
#include "rrl/io/files.h"
#include "rrl/io/memory.h"
#include "rrl/recipes/recipe_list.h"

namespace rrl::study {

/// Memory a study needs beside the controller file being read: what it holds already and what
/// its work will take, and how a message names it (" with --tests 1000000").
struct MemoryBeside {
  double bytes = 0;
  std::string what;
  double reserved = 0;  ///< address space its threads reserve (io::thread_reserve_bytes)
};

/// The parsed controller file `path` (io::parse_controller_text), refused (std::invalid_argument)
/// before it is read when three times its size (the text as it grows), and before it is parsed
/// when its text and what parsing it takes (io::json_memory_bytes), each with `beside`, need more
/// than the memory budget (io::check_memory). *parsed (if given) gets what parsing may take, a
/// bound on what the parsed file holds.
inline nlohmann::json read_controller_json(const std::string& path, const MemoryBeside& beside = {},
                                           double* parsed = nullptr) {
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode))
    io::check_memory(beside.bytes + 3.0 * static_cast<double>(st.st_size),
                     "reading --controller " + path + " (" +
                         io::format_bytes(static_cast<double>(st.st_size)) + ")" + beside.what,
                     beside.reserved);
  const std::string text = io::read_file(path);
  const double parsing = io::json_memory_bytes(text);
  if (parsed) *parsed = parsing;
  io::check_memory(beside.bytes + 2.0 * static_cast<double>(text.size()) + parsing,
                   "reading --controller " + path + " (" +
                       io::format_bytes(static_cast<double>(text.size())) + " of JSON)" +
                       beside.what,
                   beside.reserved);
  return io::parse_controller_text(text, path);
}

/// Reads the controller file `path` (read_controller_json, with `beside`) and returns
/// f(Tag<Recipe>{}, file) for the recipe of its task among `Recipes` (a recipes::RecipeList);
/// std::invalid_argument for a file that is not a controller or of a task the list does not
/// know.
template <class Recipes, class F>
auto with_controller_file(const std::string& path, F&& f, const MemoryBeside& beside = {}) {
  const nlohmann::json file = read_controller_json(path, beside);
  return Recipes::dispatch(io::controller_task(file, path), path,
                           [&](auto recipe) { return f(recipe, file); });
}

/// f(Tag<Recipe>{}) for the recipe of controller file `path`'s task among `Recipes`, the file
/// read (read_controller_json) and let go before f runs: for a study that reads its files
/// itself, each with its memory checked.
template <class Recipes, class F>
auto with_controller_task(const std::string& path, F&& f) {
  std::string task;
  {
    const nlohmann::json file = read_controller_json(path);
    task = io::controller_task(file, path);
  }
  return Recipes::dispatch(task, path, f);
}

}  // namespace rrl::study
