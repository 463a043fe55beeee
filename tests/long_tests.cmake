# The opt-in `long` tests: each covers what another default test covers for the most part, at
# several seconds more. The default suite leaves them out (`ctest --test-dir build -LE long`,
# the README's test command and .ci/run); `ctest --test-dir build -L long` runs them. CTest
# includes this file after the GoogleTest lists (tests/CMakeLists.txt), so the names exist; a
# renamed test falls back into the default suite.
set_tests_properties(
  # GoldenEpisode.SmokeOn{Libsumo,Libtraci}MatchesTheCommittedHash: one hash for both backends,
  # the same at every run (300 ticks of the smoke episode, against a whole 40-vehicle episode).
  Cli.BatchIsDeterministicAndBackendIndependent
  # MpiBatch.ShardedSummaryEqualsTheSingleProcessOne (dealt ranks give one process's result),
  # MpiBatch.TwoRanksResumeAOneProcessRun (resume across rank counts), MpiStudy.Killed... (an
  # MPI study resumed by one process).
  MpiStudy.TwoRanksWriteTheStudyOfOneProcessAndResumeAcrossRankCounts
  # MpiStudy.KilledRankEndsTheJobAndOneProcessResumeRunsEachCellOnce: the same kill -9 of rank
  # 1, the job's bounded end and one process's resume, for a study instead of a batch.
  MpiBatch.KilledRankEndsTheJobAndResumeWithOneRankCompletesEachEpisodeOnce
  # MpiTrain.TwoRanksTrainOnePolicyAndOneProcessResumesTheirCheckpoint (one process resumes a
  # two-rank checkpoint), Train.SigintFinishesTheUpdateSavesAndResumes (last.pt intact after a
  # stop), the MpiStudy kill -9 test (the job's bounded end).
  MpiTrain.KilledRankEndsTheJobWithTheLastCheckpointIntactAndOneProcessResumes
  PROPERTIES LABELS long)
