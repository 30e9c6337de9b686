#pragma once
// The outputs of one run, replaced as a set. Every file is first written into a staging folder
// beside the destination (DIR/.NAME.staging); commit() then writes the list of the new files
// (the commit record), removes the previous run's files of the same name that the new set does
// not have (old scenes), and renames the new files into DIR. Before the commit record exists an
// interruption leaves the previous set untouched; after it, the next OutputSet of the same DIR
// and NAME finishes the interrupted commit first (roll forward), so a reader never sees old and
// new files of one name mixed once a run of that name has started again. SIGINT and SIGTERM are
// held during the short commit and otherwise remove every temporary file (installSignalCleanup).
// One run per DIR/NAME at a time.
#include <functional>
#include <string>
#include <vector>

namespace graspgen {

class OutputSet {
 public:
  // owned(suffix): true for the file names NAME + suffix this kind of run writes (a stale one of
  // them is removed at commit). Creates DIR, rolls an interrupted commit forward, and creates the
  // staging folder: an unwritable DIR is an Error (BadInput) here, before any heavy work.
  OutputSet(std::string dir, std::string name, std::function<bool(const std::string& suffix)> owned);
  ~OutputSet();  // removes the staging folder unless committed
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // the staging path of NAME + suffix (write it with writeFileAtomic or a writer that does);
  // remembers it as part of the set
  std::string stage(const std::string& suffix);
  // the final path of NAME + suffix
  std::string final(const std::string& suffix) const;
  // moves the set into place (see above); the final paths, in staging order
  std::vector<std::string> commit();

 private:
  std::string dir_, name_, staging_;
  std::function<bool(const std::string&)> owned_;
  std::vector<std::string> suffixes_;
  bool committed_ = false;
};

// installs SIGINT/SIGTERM/SIGHUP handlers that remove the registered temporaries (staged files,
// writeFileAtomic's NAME.tmp.PID files, staging folders), then die of the signal as before
void installSignalCleanup();

// temporaries the signal handler removes: register before creating, unregister once renamed
// (slots are reused; at most 256 at once; beyond that a path is simply not registered)
int registerTemporary(const std::string& path, bool folder = false);
void unregisterTemporary(int slot);

}  // namespace graspgen
