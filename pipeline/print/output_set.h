// SPDX-License-Identifier: GPL-2.0-or-later
// Atomic outputs: every file of a run is written under a temporary name in the output folder and
// renamed to its final name only when the whole run succeeded. A failed run therefore leaves no
// half-written file, no stray temporary file, and the previous run's outputs untouched. A commit
// replaces the whole set: the files of the previous set that this one does not write go (the set's
// names are kept in the folder's manifest, ".outputs"; other files in the folder are never touched).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "firmware_iface/core/result.h"

namespace ae::print {

/// One output of a run: its file name and how to write it from the run's `Page` to a path.
/// A new output format is one more entry in a list of these. The path is a staged file of an
/// OutputSet: write it with write_staged_file (commit() makes the whole set durable at once);
/// write_file_atomically works too but pays its own fsyncs.
template <class Page>
struct OutputWriter {
  std::string name;
  std::function<Status(const Page& page, const std::filesystem::path& file)> write;
};

/// The name of the manifest a committed set leaves in its folder: one output name per line.
inline constexpr const char* kOutputManifest = ".outputs";

/// The files of one run in one folder.
///   auto set = OutputSet::open(dir);                       // creates dir if needed
///   AE_TRY(write_cmyk_pdf(set->stage("sheet.pdf"), ...), "failed to write the sheet");
///   AE_TRY(write_staged_file(set->stage("report.json"), json), "failed to write the report");
///   AE_TRY(set->commit(), "failed to publish the outputs");
/// Leaving scope without commit() (an error return, an exception) deletes the staged files.
class OutputSet {
 public:
  /// Open (and create if missing) the output folder. Also removes stale temporary files that an
  /// earlier run of this program left behind when it was killed: names of the form
  /// ".<name>.tmp-<pid>-<n>" or ".<name>.bak-<pid>-<n>" whose process no longer exists.
  /// @param[in] dir  the output folder
  [[nodiscard]] static Result<OutputSet> open(const std::filesystem::path& dir);

  OutputSet(OutputSet&& other) noexcept;
  OutputSet& operator=(OutputSet&& other) noexcept;
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  /// Removes every staged file that was not committed.
  ~OutputSet();

  /// A temporary path in the folder for the output `name`: "<dir>/.<name>.tmp-<pid>-<n>". The
  /// caller writes the file there; commit() gives it its final name "<dir>/<name>". Staging the
  /// same name twice returns the same path. `name` must be a plain file name (checked by commit).
  [[nodiscard]] std::filesystem::path stage(const std::string& name);

  /// One task per writer, writing `page` to the writer's staged path (stage(name)); a failure
  /// names the file. `page` and the writers must outlive the tasks, which may run in parallel.
  template <class Page>
  [[nodiscard]] std::vector<std::function<Status()>> tasks_for(const std::vector<OutputWriter<Page>>& writers,
                                                               const Page& page) {
    std::vector<std::function<Status()>> tasks;
    for (const OutputWriter<Page>& writer : writers) {
      tasks.emplace_back([&writer, &page, file = stage(writer.name)]() -> Status {
        return writer.write(page, file).context("failed to write " + writer.name);
      });
    }
    return tasks;
  }

  /// The names staged so far, in staging order.
  [[nodiscard]] std::vector<std::string> names() const;

  /// fsync every staged file (and the new manifest) together, then rename each to its final name
  /// and fsync the folder once. Fails, before renaming anything, when a staged file was never
  /// written or a name is not a plain file name. If a rename fails midway, the files already renamed are rolled back to
  /// their previous versions (kept as hard links meanwhile). On failure every staged file is removed. On success the
  /// manifest is replaced by this set's names, and each regular file the previous manifest named that this set does not
  /// is removed (a name that is not a plain file name is ignored).
  [[nodiscard]] Status commit();

  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }
  /// The final path of `name`: dir() / name.
  [[nodiscard]] std::filesystem::path final_path(const std::string& name) const { return dir_ / name; }

 private:
  struct Staged {
    std::string name;
    std::filesystem::path temp;
  };

  explicit OutputSet(std::filesystem::path dir) : dir_{std::move(dir)} {}
  void discard() noexcept;

  std::filesystem::path dir_;
  std::vector<Staged> staged_;
};

/// Write a staged file of an OutputSet (a path from stage()): created anew (an existing file or
/// link there is an error), written whole, its write-back started but not waited for. Not
/// durable by itself: OutputSet::commit() fsyncs the whole set in one batch, which costs one
/// journal commit instead of one per file (about 8 ms each here).
/// @param[in] file   the staged path; its folder must exist
/// @param[in] bytes  the whole content
/// @return ok, or an error naming the file (a partly written file is removed)
[[nodiscard]] Status write_staged_file(const std::filesystem::path& file, std::string_view bytes);

/// Write one file atomically: to ".<name>.tmp-<pid>-<n>" beside it, fsync, rename over `file`,
/// fsync the folder. On failure `file` keeps its previous content and the temporary is removed.
/// @param[in] file   destination; its folder must exist
/// @param[in] bytes  the whole content
[[nodiscard]] Status write_file_atomically(const std::filesystem::path& file, std::string_view bytes);

}  // namespace ae::print
