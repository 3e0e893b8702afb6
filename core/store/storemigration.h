#pragma once

#include "data/progress.h"

#include <QString>

namespace failurespot {

class LabelStore;

// Copies a whole project from one label database to another, either backend to either:
// datasets, trajectories, annotations, the event log with its undo/redo state, model versions
// and rounds, row for row with their ids, so undo, redo and every reference behave the same
// afterwards. The source is read from one consistent snapshot (annotators may keep working);
// the target is written in one transaction, all or nothing. A target that holds any row is
// refused with StoreError(Conflict) unless `force`, which replaces its contents. Both stores
// must be at the same schema version (opening a LabelStore migrates it). `progress` gets rows
// copied of the total with the table's name; when it returns false the copy throws Cancelled
// and the target is left as it was. Returns the number of rows copied.
qint64 copyLabelStore(LabelStore &from, LabelStore &to, bool force, const ProgressCallback &progress = {});

} // namespace failurespot
