#pragma once

#include <QString>

namespace failurespot {

// Which part of an experiment's cells one process computes: shard `index` of `count`, counted
// from 1 (SLURM's `--array=1-N` hands out $SLURM_ARRAY_TASK_ID the same way). A cell belongs
// to the shard its stable hash falls into, so every shard sees the same cell list and a cell's
// shard depends on neither the order of the cells nor on anything but its own identity and N.
struct ShardSpec
{
    int index = 1;
    int count = 1;

    bool isWhole() const { return count == 1; }
    // `cellId` is the cell's path under cells/ without the extension ("pi0/safe-mlp/seed0").
    bool owns(const QString &cellId) const;
    QString text() const { return QStringLiteral("%1/%2").arg(index).arg(count); }
};

// Parses "I/N" with 1 <= I <= N. Throws DataError naming --shard and saying what is wrong
// ("3/2": the index is past the count; "0/0", "x/4": not a shard).
ShardSpec parseShardSpec(const QString &text);

// The first 8 bytes of the SHA-1 of the id's UTF-8, big-endian: the same on every machine, Qt
// version and run (qHash is seeded per process, so it cannot serve).
quint64 stableCellHash(const QString &cellId);

} // namespace failurespot
