#pragma once

#include "progress.h"
#include "rolloutdataset.h"

namespace failurespot {

struct ConversionOptions
{
    int limit = -1;          // convert only the first `limit` trajectories (-1 = all)
    bool frames = true;      // copy in-file frames and video frames into the file
    bool skipProblems = true; // leave out trajectories that fail to load (reported in notes)
};

struct ConversionReport
{
    int written = 0;
    QStringList skipped; // DataError texts of trajectories left out
};

// Writes `source` as a FailureSpot rollout file at `path` (atomically: the file appears only
// when complete). Throws DataError, or Cancelled when `progress` returns false.
ConversionReport convertDataset(const RolloutDataset &source, const QString &path,
                                const ConversionOptions &options = {},
                                const ProgressCallback &progress = {});

} // namespace failurespot
