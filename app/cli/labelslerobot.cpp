#include "labelslerobot.h"

#include "command.h"

#include "data/datasetfingerprint.h"
#include "data/rolloutdataset.h"
#include "store/labelexport.h"
#include "store/lerobotlabels.h"
#include "store/storeerror.h"

#include <QSaveFile>

namespace failurespot::cli {

int exportLerobotLabels(LabelStore &store, const QString &dataPath, const QString &output)
{
    if (dataPath.isEmpty())
        return fail(QStringLiteral("labels"),
                    QStringLiteral("--format lerobot needs --data FOLDER: the LeRobot dataset gives the episode indices and the frame rate"));
    const auto dataset = openRolloutDataset(dataPath);
    const QString fingerprint = datasetFingerprint(*dataset);
    const LabelSet labels = collectLabels(store, fingerprint);
    const QByteArray lines = lerobotLabelLines(labels, *dataset, fingerprint);
    QSaveFile out(output);
    if (!out.open(QIODevice::WriteOnly) || out.write(lines) != lines.size() || !out.commit())
        throw StoreError(StoreError::Io, output, QString(), QString(), QStringLiteral("cannot write: %1").arg(out.errorString()));
    err() << QStringLiteral("labels: wrote %1 labeled episodes of %2 to %3\n").arg(lines.count('\n')).arg(dataPath, output);
    return Ok;
}

} // namespace failurespot::cli
