#include "shardspec.h"

#include "data/dataerror.h"

#include <QCryptographicHash>
#include <QStringList>

namespace failurespot {

namespace {

DataError shardError(const QString &text, const QString &why)
{
    return DataError(QString(), QString(), QStringLiteral("--shard"),
                     QStringLiteral("'%1' is not a shard: %2 (write I/N with 1 <= I <= N, e.g. 2/4)").arg(text, why));
}

} // namespace

bool ShardSpec::owns(const QString &cellId) const
{
    return count <= 1 || int(stableCellHash(cellId) % quint64(count)) == index - 1;
}

ShardSpec parseShardSpec(const QString &text)
{
    const QStringList parts = text.trimmed().split(u'/');
    if (parts.size() != 2)
        throw shardError(text, QStringLiteral("expected two numbers separated by '/'"));
    bool okIndex = false, okCount = false;
    const int index = parts[0].trimmed().toInt(&okIndex);
    const int count = parts[1].trimmed().toInt(&okCount);
    if (!okIndex || !okCount)
        throw shardError(text, QStringLiteral("the index and the count must be whole numbers"));
    if (count < 1)
        throw shardError(text, QStringLiteral("the count must be at least 1"));
    if (index < 1 || index > count)
        throw shardError(text, QStringLiteral("the index must be between 1 and the count %1").arg(count));
    return ShardSpec{index, count};
}

quint64 stableCellHash(const QString &cellId)
{
    const QByteArray digest = QCryptographicHash::hash(cellId.toUtf8(), QCryptographicHash::Sha1);
    quint64 h = 0;
    for (int k = 0; k < 8; ++k)
        h = (h << 8) | quint64(quint8(digest[k]));
    return h;
}

} // namespace failurespot
