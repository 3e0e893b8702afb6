#pragma once

#include <QString>

namespace failurespot {

// Where the workbench keeps the detector files of a project. Next to a SQLite label database
// (`<db>.models/`), so a project folder carries its models. A server database has no folder of
// its own (its location is a URL): the files go to this user's data location,
// `<AppDataLocation>/models/<dataset fingerprint>/`, and never into the working directory.
QString modelDirectoryFor(const QString &storeLocation, const QString &datasetFingerprint);

// The label database the workbench opens for a dataset when none is given: next to the dataset
// (defaultLabelDatabasePath) when that database exists or its folder is writable; otherwise
// (read-only shared data, a mounted archive) one in this user's data location, named after the
// dataset and a hash of its absolute path, so each dataset keeps its own. `*elsewhere` tells
// which.
QString workbenchLabelDatabasePath(const QString &datasetPath, bool *elsewhere = nullptr);

// The label database for a dataset in this user's data location (creating its folder), as
// workbenchLabelDatabasePath falls back to; also for example data that is not the user's.
QString userLabelDatabasePath(const QString &datasetPath);

} // namespace failurespot
