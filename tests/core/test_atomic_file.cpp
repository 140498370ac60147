// writeFileAtomically: a file is the old one or the whole new one, whatever
// happens — a failed write, a full disk, a kill — and nothing else is left in
// the directory; errors say what the system said.

#include <QDir>

#include <csignal>
#include <fstream>
#include <string>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/atomic_file.h"
#include "test_support.h"

using namespace wm;

namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
}  // namespace

class TestAtomicFile : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  std::string path(const char* name) { return dir_.filePath(name).toStdString(); }
  QStringList entries() { return QDir(dir_.path()).entryList(QDir::Files | QDir::Hidden | QDir::System); }

 private slots:
  void writesAndReplacesKeepingPermissions() {
    const std::string p = path("a.txt");
    writeFileAtomically(p, "first");
    QCOMPARE(slurp(p), std::string("first"));
    QCOMPARE(::chmod(p.c_str(), 0640), 0);
    writeFileAtomically(p, "second, longer");
    QCOMPARE(slurp(p), std::string("second, longer"));
    struct stat st {};
    QCOMPARE(::stat(p.c_str(), &st), 0);
    QCOMPARE(static_cast<int>(st.st_mode & 0777), 0640);
    QCOMPARE(entries(), QStringList{"a.txt"});
  }

  void errorsSayWhatTheSystemSaid() {
    WM_EXPECT_ERROR(writeFileAtomically(path("no/such/dir/x.txt"), "x"), ErrorKind::Io, "x.txt", "No such file or directory",
                    "nothing was written");
    WM_EXPECT_ERROR(writeFileAtomically(dir_.path().toStdString(), "x"), ErrorKind::Io, "Is a directory");
  }

  // A write that fails part way (here: the file-size limit, as a full disk
  // would) leaves the old file as it was and no partial file beside it.
  void aFailedWriteLeavesTheOldFileAndNoDebris() {
    const std::string p = path("b.txt");
    writeFileAtomically(p, "the old content");
    const pid_t child = fork();
    if (child == 0) {
      std::signal(SIGXFSZ, SIG_IGN);
      rlimit limit{4096, 4096};
      setrlimit(RLIMIT_FSIZE, &limit);
      try {
        writeFileAtomically(p, std::string(1 << 20, 'x'));
        _exit(1);  // should not have succeeded
      } catch (const WireMeshError& e) {
        const std::string msg = e.what();
        _exit(msg.find("File too large") != std::string::npos && msg.find("previous file is unchanged") != std::string::npos ? 0 : 2);
      }
    }
    int status = 0;
    QCOMPARE(waitpid(child, &status, 0), child);
    QVERIFY(WIFEXITED(status));
    QCOMPARE(WEXITSTATUS(status), 0);
    QCOMPARE(slurp(p), std::string("the old content"));
    QVERIFY2(entries().filter("b.txt").size() == 1, qPrintable(entries().join(", ")));
  }

  // Killed mid-write: the old file or the whole new one, never a mix, never a
  // leftover temporary.
  void aKillLeavesTheOldOrTheWholeNewFile() {
    // Without O_TMPFILE (an old overlay file system) a kill can leave the
    // hidden temporary behind; the content is still old or new.
    const int probe = ::open(dir_.path().toUtf8().constData(), O_TMPFILE | O_WRONLY, 0600);
    const bool unnamed = probe >= 0;
    if (probe >= 0) ::close(probe);
    const std::string p = path("c.bin");
    writeFileAtomically(p, "old");
    const std::string big(64 << 20, 'n');
    for (int attempt = 0; attempt < 5; ++attempt) {
      const pid_t child = fork();
      if (child == 0) {
        writeFileAtomically(p, big);
        _exit(0);
      }
      usleep(2000 * attempt);
      kill(child, SIGKILL);
      int status = 0;
      waitpid(child, &status, 0);
      const std::string now = slurp(p);
      QVERIFY(now == "old" || now == big);
      if (unnamed) QVERIFY2(entries().filter("c.bin").size() == 1, qPrintable(entries().join(", ")));
    }
  }
};

QTEST_GUILESS_MAIN(TestAtomicFile)
#include "test_atomic_file.moc"
