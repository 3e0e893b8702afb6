#pragma once

#include <QMap>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <map>
#include <vector>

namespace failurespot {

// One entry of meta/info.json's `features`.
struct LerobotFeature
{
    QString key;               // "observation.state", "action", "observation.images.top", ...
    QString dtype;             // "float32", "int64", "bool", "video", "image", "string", ...
    std::vector<int> shape;
    QStringList names;         // flattened; empty when info.json gives none
    int width() const;         // product of the shape (1 for a scalar)
    bool isCamera() const { return dtype == QLatin1String("video") || dtype == QLatin1String("image"); }
    bool isNumeric() const;
};

// Where one episode's frames of one video feature are: the file and the time it starts at
// (0 in v2.1, where each episode has its own file).
struct LerobotVideoRef
{
    QString path;
    double fromTimestamp = 0.0;
};

struct LerobotEpisode
{
    int index = 0;             // episode_index
    int length = 0;
    QStringList tasks;
    int taskIndex = -1;        // of tasks.first()
    QString dataFile;          // absolute
    int64_t firstRow = 0;      // its rows in dataFile: [firstRow, firstRow + length)
    std::map<QString, LerobotVideoRef> videos; // per video feature key
    int success = -1;          // an episode-level success field: 1, 0, or -1 when absent
};

// A LeRobot dataset's metadata, v2.1 (meta/episodes.jsonl, meta/tasks.jsonl, one parquet file
// per episode) or v3.0 (meta/episodes/chunk-*/file-*.parquet, meta/tasks.parquet, data and video
// files holding many episodes). Throws DataError naming the file and the field.
struct LerobotMeta
{
    QString root;
    QString version;           // codebase_version: "v2.1", "v3.0"
    int majorVersion = 0;
    double fps = 0.0;
    QString robotType;
    QString dataPath;          // the templates as info.json gives them
    QString videoPath;
    std::vector<LerobotFeature> features; // in info.json's key order (sorted)
    QMap<int, QString> tasks;  // task_index -> description
    std::vector<LerobotEpisode> episodes; // by episode_index

    static bool looksLike(const QString &folder); // has meta/info.json
    static LerobotMeta load(const QString &folder);
    const LerobotFeature *feature(const QString &key) const;
};

// Python's str.format as LeRobot's templates use it: {name} and {name:03d}. Throws DataError
// naming `file` and `field` for a placeholder it has no value for.
QString formatLerobotTemplate(const QString &pattern, const std::map<QString, QString> &values,
                              const QString &file, const QString &field);

} // namespace failurespot
