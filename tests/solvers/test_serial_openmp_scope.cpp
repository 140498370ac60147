// SerialOpenMpScope: CHOLMOD's OpenMP regions (4 threads, whatever the
// machine has) run on the calling thread inside it, and only there; the
// solver's own regions get their team back inside a ParallelOpenMpScope and
// after the scope.

#include <omp.h>

#include <atomic>
#include <thread>

#include "solvers/backend/serial_openmp_scope.h"
#include "test_support.h"

using namespace wm;

namespace {

// The team a region asking for 4 threads gets, as CHOLMOD's
// `num_threads(CHOLMOD_OMP_NUM_THREADS)` regions ask.
int teamOfFour() {
  int team = 0;
#pragma omp parallel num_threads(4)
  {
#pragma omp single
    team = omp_get_num_threads();
  }
  return team;
}

}  // namespace

class TestSerialOpenMpScope : public QObject {
  Q_OBJECT
 private slots:
  void regionsInsideTheScopeRunOnTheCallingThread() {
    const int outside = teamOfFour();
    {
      const SerialOpenMpScope serial;
      QCOMPARE(teamOfFour(), 1);
      {
        const SerialOpenMpScope nested;  // a scope inside a scope restores the serial one
        QCOMPARE(teamOfFour(), 1);
      }
      QCOMPARE(teamOfFour(), 1);
    }
    QCOMPARE(teamOfFour(), outside);
  }

  // The setting is the thread's own: the UI thread or a second solve keep
  // their teams while one thread is inside the scope.
  void otherThreadsKeepTheirTeams() {
    const int outside = teamOfFour();
    std::atomic<int> phase{0};
    int otherTeam = -1;
    std::thread other([&] {
      while (phase.load() < 1) std::this_thread::yield();
      otherTeam = teamOfFour();
      phase = 2;
    });
    int ownTeam = -1;
    {
      const SerialOpenMpScope serial;
      phase = 1;
      while (phase.load() < 2) std::this_thread::yield();
      ownTeam = teamOfFour();
    }
    other.join();
    QCOMPARE(ownTeam, 1);
    QCOMPARE(otherTeam, outside);
  }

  // A callback run inside the serial scope (Ceres' iteration callback
  // measuring the net) gets the levels it was given, then the serial ones.
  void aParallelScopeInsideGivesTheTeamBack() {
    const int levels = openMpActiveLevels();
    const int outside = teamOfFour();
    const SerialOpenMpScope serial;
    {
      const ParallelOpenMpScope own(levels);
      QCOMPARE(teamOfFour(), outside);
    }
    QCOMPARE(teamOfFour(), 1);
  }
};

QTEST_GUILESS_MAIN(TestSerialOpenMpScope)
#include "test_serial_openmp_scope.moc"
