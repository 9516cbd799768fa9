// SPDX-License-Identifier: MIT
/// \file The `tandem` command-line tool: formulas, automata, language, plans and the demo.
///
/// Exit status: 0 on success, 1 when the answer is "no" or an input was bad, 2 on a usage
/// error (see shared CLI contract in the README).

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#define TANDEM_CLI_HUGE_PAGES 1
#endif

#include <tandem/version.hpp>

#include "args.hpp"
#include "commands.hpp"

#ifdef TANDEM_CLI_HUGE_PAGES
// Memory policy of the tool. A page fault costs about 15 us on the virtual machines the
// benchmarks run on (a 4 KiB page; 0.35 us per 4 KiB with a 2 MiB transparent huge page),
// so faulting in fresh memory was half of `tandem dfa` on a 2,048-state automaton. The
// heap therefore grows in large steps, keeps what it got, serves blocks up to 32 MiB
// itself, and its new regions (and bigger blocks, mapped on their own) are advised to use
// transparent huge pages. Only the tool does this; the library leaves malloc alone.
namespace {

constexpr std::uintptr_t huge_page = std::uintptr_t{1} << 21U;
constexpr std::size_t mmap_threshold = std::size_t{32} << 20U;  // glibc's largest
constexpr std::size_t watch_size = std::size_t{64} << 10U;
std::atomic<std::uintptr_t> heap_advised{0};  // the heap is advised up to here
std::atomic<bool> huge_pages_on{false};

void advise_huge_pages(std::uintptr_t begin, std::uintptr_t end) {
  begin = (begin + huge_page - 1) & ~(huge_page - 1);
  end &= ~(huge_page - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

void use_huge_pages() {
  ::mallopt(M_MMAP_THRESHOLD, static_cast<int>(mmap_threshold));
  ::mallopt(M_TOP_PAD, 64 << 20);
  ::mallopt(M_TRIM_THRESHOLD, 1 << 30);
  heap_advised.store(reinterpret_cast<std::uintptr_t>(::sbrk(0)));
  huge_pages_on.store(true);
}

// After a big allocation: advise a block mapped on its own, and what the heap grew by.
void after_allocation(void* p, std::size_t size) {
  if (!huge_pages_on.load(std::memory_order_relaxed)) return;
  if (size >= mmap_threshold) {
    const auto b = reinterpret_cast<std::uintptr_t>(p);
    advise_huge_pages(b, b + size);
    return;
  }
  const auto top = reinterpret_cast<std::uintptr_t>(::sbrk(0));
  std::uintptr_t done = heap_advised.load(std::memory_order_relaxed);
  if (top > done && heap_advised.compare_exchange_strong(done, top)) advise_huge_pages(done, top);
}

}  // namespace

/// Every `new` of the tool (the standard's replaceable allocation function; the array and
/// nothrow forms call it, and the default `delete` frees with std::free).
void* operator new(std::size_t size) {
  if (size == 0) size = 1;
  for (;;) {
    if (void* p = std::malloc(size)) {
      if (size >= watch_size) after_allocation(p, size);
      return p;
    }
    std::new_handler handler = std::get_new_handler();
    if (handler == nullptr) throw std::bad_alloc();
    handler();
  }
}
#endif

namespace {

void print_usage(std::ostream& out) {
  out << "usage: tandem <command> [options] [arguments]\n\ncommands:\n";
  std::size_t width = 0;
  for (const auto& c : tandem::cli::commands()) width = std::max(width, std::string(c.name).size());
  for (const auto& c : tandem::cli::commands())
    out << "  " << c.name << std::string(width + 2 - std::string(c.name).size(), ' ') << c.summary
        << "\n";
  out << "\n'tandem <command> --help' tells more. tandem " TANDEM_VERSION "\n";
}

}  // namespace

int main(int argc, char** argv) {
#ifdef TANDEM_CLI_HUGE_PAGES
  use_huge_pages();
#endif
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_usage(args.empty() ? std::cerr : std::cout);
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    std::cout << "tandem " TANDEM_VERSION "\n";
    return 0;
  }
  const std::string name = args[0];
  args.erase(args.begin());
  for (const auto& c : tandem::cli::commands()) {
    if (c.name != name) continue;
    try {
      return c.run(args, std::cin, std::cout, std::cerr);
    } catch (const tandem::cli::UsageError& e) {
      std::cerr << "tandem " << name << ": " << e.what() << "\n(try 'tandem " << name
                << " --help')\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "tandem: unknown command '" << name << "'\n";
  print_usage(std::cerr);
  return 2;
}
