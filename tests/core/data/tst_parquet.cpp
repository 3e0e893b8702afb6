#include "data/dataerror.h"
#include "data/lerobotcolumns.h"
#include "data/parquet/columnarfile.h"
#include "data/parquet/parquetmetadata.h"
#include "parquettestwriter.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace failurespot;
using namespace failurespot::parquet;
using testparquet::Column;
using testparquet::Options;

namespace {

const QString kLerobot = QStringLiteral(FS_SHARED_DATA_DIR "/lerobot-g1");

// Columns that exercise every supported type, nulls in a scalar, in a list and in a list's
// elements, empty lists, and an image column of PNG-like bytes.
std::vector<Column> sampleColumns(int rows)
{
    std::vector<double> ids, halves, flags, ints;
    std::vector<std::vector<double>> vectors;
    std::vector<QByteArray> images, tasks;
    for (int r = 0; r < rows; ++r) {
        ids.push_back(1e10 + r);       // beyond INT32
        halves.push_back(r * 0.5);
        flags.push_back(r % 3 == 0);
        ints.push_back(r % 4 - 1);
        vectors.push_back({r * 1.0, -r * 2.0, r * 0.25});
        images.push_back(QByteArray("\x89PNG\r\n", 6) + QByteArray(r % 7 + 1, char('a' + r % 26)));
        tasks.push_back(r % 5 < 3 ? QByteArray("pick") : QByteArray("place the cup"));
    }
    std::vector<Column> columns = {
        testparquet::scalarColumn(QStringLiteral("index"), PhysicalType::Int64, ids),
        testparquet::scalarColumn(QStringLiteral("timestamp"), PhysicalType::Double, halves),
        testparquet::scalarColumn(QStringLiteral("next.success"), PhysicalType::Boolean, flags),
        testparquet::scalarColumn(QStringLiteral("reward"), PhysicalType::Int32, ints),
        testparquet::listColumn(QStringLiteral("observation.state"), PhysicalType::Float, vectors),
        testparquet::bytesColumn(QStringLiteral("observation.images.top"), images),
        testparquet::bytesColumn(QStringLiteral("task"), tasks),
    };
    Column &reward = columns[3];
    reward.optional = true;
    reward.nullRows.resize(size_t(rows));
    for (int r = 0; r < rows; r += 4)
        reward.nullRows[size_t(r)] = true;
    Column &state = columns[4];
    state.nullRows.resize(size_t(rows));
    state.nullElements.resize(size_t(rows));
    for (int r = 0; r < rows; ++r) {
        state.nullRows[size_t(r)] = r % 10 == 9;
        state.nullElements[size_t(r)] = {false, r % 6 == 1, false};
        if (r % 10 == 5)
            state.numbers[size_t(r)].clear(), state.nullElements[size_t(r)].clear(); // an empty list
    }
    return columns;
}

void checkColumnsEqual(const std::vector<Column> &written, const ColumnarFile &file)
{
    QCOMPARE(file.rowCount(), int64_t(written.front().rows()));
    for (const Column &c : written) {
        const ColumnValues v = file.readWholeColumn(c.name);
        QCOMPARE(v.rows(), int64_t(c.rows()));
        for (int r = 0; r < c.rows(); ++r) {
            const bool nullRow = !c.nullRows.empty() && c.nullRows[size_t(r)];
            QVERIFY2(v.isNull(r) == nullRow, qPrintable(QStringLiteral("%1 row %2 of %3, %4 null-row flags, length %5").arg(c.name).arg(r).arg(v.rows()).arg(v.nullRow.size()).arg(v.rowLength(r))));
            if (c.type == PhysicalType::ByteArray) {
                QCOMPARE(v.bytes[size_t(v.offsets[size_t(r)])], c.bytes[size_t(r)]);
                continue;
            }
            if (nullRow && c.list) {
                QCOMPARE(v.rowLength(r), int64_t(0));
                continue;
            }
            if (nullRow) {
                QVERIFY(v.isNullValue(size_t(r)));
                continue;
            }
            const auto &row = c.numbers[size_t(r)];
            QCOMPARE(v.rowLength(r), int64_t(row.size()));
            for (size_t e = 0; e < row.size(); ++e) {
                const size_t i = size_t(v.offsets[size_t(r)]) + e;
                const bool nullElement = !c.nullElements.empty() && c.nullElements[size_t(r)][e];
                QCOMPARE(v.isNullValue(i), nullElement);
                if (!nullElement)
                    QCOMPARE(v.number(i), c.type == PhysicalType::Float ? double(float(row[e])) : row[e]);
            }
        }
    }
}

// sampleColumns(rows) written with `options` as `name` in `dir`; returns the path.
QString writeSample(const QTemporaryDir &dir, const QString &name, int rows, const Options &options)
{
    const QString path = dir.filePath(name);
    testparquet::writeParquetFile(path, sampleColumns(rows), options);
    return path;
}

QString errorOf(const QString &path, const QString &column = QString())
{
    try {
        const auto file = openColumnarFile(path);
        if (!column.isEmpty())
            file->readWholeColumn(column);
    } catch (const DataError &e) {
        return e.text();
    }
    return QString();
}

// Twelve doubles in one required column, uncompressed, dictionary-encoded: 1.5 eight times
// (an RLE run of index 0) then 2.5, 3.5, 1.5, 2.5 (one bit-packed group), so the data page's
// values are [bit width 2][run header 0x10][index 0][group header 0x03][two packed bytes].
// `at` is where they begin in `bytes`, found through the footer as a reader would.
struct DictionaryFile
{
    QByteArray bytes;
    qsizetype at = 0;
};

DictionaryFile dictionaryFile()
{
    Options o;
    o.codec = Codec::Uncompressed;
    o.dictionary = true;
    std::vector<double> values(8, 1.5);
    values.insert(values.end(), {2.5, 3.5, 1.5, 2.5});
    DictionaryFile f;
    f.bytes = testparquet::writeParquet({testparquet::scalarColumn(QStringLiteral("x"), PhysicalType::Double, values)}, o);
    uint32_t footer = 0;
    std::memcpy(&footer, f.bytes.constData() + f.bytes.size() - 8, 4);
    const auto *data = reinterpret_cast<const uint8_t *>(f.bytes.constData());
    const FileMetaData meta = decodeFileMetaData(data + f.bytes.size() - 8 - footer, footer);
    const int64_t page = meta.rowGroups.at(0).columns.at(0).dataPageOffset;
    f.at = qsizetype(page) + qsizetype(decodePageHeader(data + page, size_t(f.bytes.size() - page)).headerSize);
    return f;
}

} // namespace

class TestParquet : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void roundTripsEveryVariant_data();
    void roundTripsEveryVariant();
    void readsOneRowGroupOfOneColumn();
    void readsOnlyTheColumnsAskedFor();
    void brokenFilesGiveNamedErrors();
    void unsupportedFeaturesAreNamed();
    void levelsAbove255AreUnsupported();
    void dictionaryIndexErrorsAreNamed();
    void readsEpisodeRowsStraightIntoAMatrix();
    void readsTheRealLerobotFiles();
};

void TestParquet::roundTripsEveryVariant_data()
{
    QTest::addColumn<int>("codec");
    QTest::addColumn<bool>("pageV2");
    QTest::addColumn<bool>("dictionary");
    const std::pair<Codec, const char *> codecs[] = {
        {Codec::Uncompressed, "plain"}, {Codec::Snappy, "snappy"}, {Codec::Zstd, "zstd"}, {Codec::Gzip, "gzip"}};
    for (const auto &[codec, name] : codecs) {
        for (bool v2 : {false, true}) {
            for (bool dictionary : {false, true}) {
                QTest::addRow("%s %s %s", name, v2 ? "v2" : "v1", dictionary ? "dictionary" : "plain")
                    << int(codec) << v2 << dictionary;
            }
        }
    }
}

void TestParquet::roundTripsEveryVariant()
{
    QFETCH(int, codec);
    QFETCH(bool, pageV2);
    QFETCH(bool, dictionary);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("t.parquet"));
    Options o;
    o.codec = Codec(codec);
    o.pageV2 = pageV2;
    o.dictionary = dictionary;
    o.rowsPerGroup = 37; // several row groups, the last one short
    o.rowsPerPage = 10;  // several pages per chunk
    const std::vector<Column> columns = sampleColumns(100);
    testparquet::writeParquetFile(path, columns, o);
    const auto file = openColumnarFile(path);
    QCOMPARE(file->rowGroupCount(), 3);
    QCOMPARE(file->columnNames().size(), int(columns.size()));
    checkColumnsEqual(columns, *file);
}

void TestParquet::readsOneRowGroupOfOneColumn()
{
    QTemporaryDir dir;
    Options o;
    o.rowsPerGroup = 40;
    const QString path = writeSample(dir, QStringLiteral("t.parquet"), 100, o);
    const auto file = openColumnarFile(path);
    QCOMPARE(file->rowGroupRows(2), int64_t(20));
    const ColumnValues ts = file->readColumn(QStringLiteral("timestamp"), 1);
    QCOMPARE(ts.rows(), int64_t(40));
    QCOMPARE(ts.number(0), 20.0); // row 40 of the file, 40 * 0.5
    QVERIFY(errorOf(path, QStringLiteral("no.such")).contains(QStringLiteral("no such column")));
}

// A column whose pages are destroyed still leaves the other columns readable: the reader only
// touches the chunks of the columns asked for.
void TestParquet::readsOnlyTheColumnsAskedFor()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("t.parquet"));
    std::vector<Column> columns = {
        testparquet::scalarColumn(QStringLiteral("a"), PhysicalType::Double, {1, 2, 3, 4}),
        testparquet::scalarColumn(QStringLiteral("b"), PhysicalType::Double, {5, 6, 7, 8}),
    };
    Options o;
    o.codec = Codec::Uncompressed;
    QByteArray bytes = testparquet::writeParquet(columns, o);
    // Column b's values are the last 32 bytes before the footer of a's chunk... find them by value.
    double six = 6;
    const qsizetype at = bytes.indexOf(QByteArray(reinterpret_cast<const char *>(&six), 8));
    QVERIFY(at > 0);
    // Corrupt b's page header (just before its first value) so decoding b must fail.
    for (qsizetype i = at - 8 - 12; i < at - 8; ++i)
        bytes[i] = char(0xff);
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(bytes);
    f.close();
    const auto file = openColumnarFile(path);
    const ColumnValues a = file->readWholeColumn(QStringLiteral("a"));
    QCOMPARE(a.doubles, (std::vector<double>{1, 2, 3, 4}));
    QVERIFY(errorOf(path, QStringLiteral("b")).contains(QStringLiteral("'b'")));
}

void TestParquet::brokenFilesGiveNamedErrors()
{
    QTemporaryDir dir;
    const QByteArray good = testparquet::writeParquet(sampleColumns(20), Options());
    auto write = [&](const QString &name, const QByteArray &bytes) {
        const QString path = dir.filePath(name);
        QFile f(path);
        f.open(QIODevice::WriteOnly);
        f.write(bytes);
        return path;
    };
    const QString truncated = write(QStringLiteral("truncated.parquet"), good.left(good.size() - 30));
    QVERIFY2(errorOf(truncated).contains(QStringLiteral("truncated.parquet: truncated footer")), qPrintable(errorOf(truncated)));
    QByteArray lying = good;
    const uint32_t huge = 1u << 30;
    std::memcpy(lying.data() + lying.size() - 8, &huge, 4);
    const QString claims = write(QStringLiteral("claims.parquet"), lying);
    QVERIFY2(errorOf(claims).contains(QStringLiteral("truncated footer: it claims")), qPrintable(errorOf(claims)));
    QByteArray magic = good;
    magic[0] = 'X';
    const QString badMagic = write(QStringLiteral("magic.parquet"), magic);
    QVERIFY2(errorOf(badMagic).contains(QStringLiteral("magic.parquet: bad magic")), qPrintable(errorOf(badMagic)));
    const QString empty = write(QStringLiteral("empty.parquet"), QByteArray());
    QVERIFY(errorOf(empty).contains(QStringLiteral("bad magic")));

    Options longPage;
    longPage.pageSizeBeyondFile = true;
    const QString pagePath = write(QStringLiteral("page.parquet"), testparquet::writeParquet(sampleColumns(20), longPage));
    const QString pageError = errorOf(pagePath, QStringLiteral("timestamp"));
    QVERIFY2(pageError.contains(QStringLiteral("field 'timestamp'")) && pageError.contains(QStringLiteral("runs past the end")),
             qPrintable(pageError));

    Options wrongType;
    wrongType.chunkTypeDisagrees = true;
    const QString typePath = write(QStringLiteral("type.parquet"), testparquet::writeParquet(sampleColumns(20), wrongType));
    const QString typeError = errorOf(typePath, QStringLiteral("timestamp"));
    QVERIFY2(typeError.contains(QStringLiteral("field 'timestamp': wrong type: the column chunk holds FLOAT but the schema says DOUBLE")),
             qPrintable(typeError));

    // Garbage where the footer should be: refused as malformed, never a crash.
    QByteArray garbled = good;
    uint32_t footer = 0;
    std::memcpy(&footer, good.constData() + good.size() - 8, 4);
    for (qsizetype i = good.size() - 8 - footer; i < good.size() - 8; ++i)
        garbled[i] = char(0xfe);
    QVERIFY(errorOf(write(QStringLiteral("garbled.parquet"), garbled)).contains(QStringLiteral("malformed footer")));
}

void TestParquet::unsupportedFeaturesAreNamed()
{
    QTemporaryDir dir;
    Options delta;
    delta.declaredEncoding = 5;
    const QString path = writeSample(dir, QStringLiteral("delta.parquet"), 10, delta);
    QCOMPARE(errorOf(path, QStringLiteral("index")),
             QStringLiteral("unsupported parquet feature encoding DELTA_BINARY_PACKED in %1, column index").arg(path));
    Options codec;
    codec.declaredCodec = 5;
    const QString lz4 = writeSample(dir, QStringLiteral("lz4.parquet"), 10, codec);
    QCOMPARE(errorOf(lz4, QStringLiteral("timestamp")),
             QStringLiteral("unsupported parquet feature compression LZ4 in %1, column timestamp").arg(lz4));
}

void TestParquet::levelsAbove255AreUnsupported()
{
    QTemporaryDir dir;
    Options deep;
    deep.nestFirstColumn = 256; // the column "index" (required) under 256 optional groups: 256 levels
    const QString path = writeSample(dir, QStringLiteral("deep.parquet"), 10, deep);
    QCOMPARE(errorOf(path, QStringLiteral("nest0")),
             QStringLiteral("unsupported parquet feature definition levels above 255 (here 256) in %1, column nest0").arg(path));
    // 255 levels are not refused for their depth (the pages, written without levels, then fail as corrupt).
    deep.nestFirstColumn = 255;
    const QString limit = writeSample(dir, QStringLiteral("limit.parquet"), 10, deep);
    const QString limitError = errorOf(limit, QStringLiteral("nest0"));
    QVERIFY2(!limitError.isEmpty() && !limitError.contains(QStringLiteral("above 255")), qPrintable(limitError));
}

void TestParquet::dictionaryIndexErrorsAreNamed()
{
    QTemporaryDir dir;
    const DictionaryFile good = dictionaryFile();
    QCOMPARE(good.bytes.mid(good.at, 4), QByteArray("\x02\x10\x00\x03", 4)); // the layout the cases below break
    auto write = [&](const QString &name, const QByteArray &bytes) {
        const QString path = dir.filePath(name);
        QFile f(path);
        f.open(QIODevice::WriteOnly | QIODevice::Truncate);
        f.write(bytes);
        return path;
    };
    const auto x = openColumnarFile(write(QStringLiteral("good.parquet"), good.bytes))->readColumn(QStringLiteral("x"), 0);
    QCOMPARE(x.doubles.size(), size_t(12));
    QCOMPARE(x.doubles[8], 2.5);
    QCOMPARE(x.doubles[9], 3.5);

    QByteArray beyond = good.bytes;
    beyond[good.at + 4] = char(0xff); // the group's first index becomes 3, of a dictionary of 3 values
    const QString beyondPath = write(QStringLiteral("beyond.parquet"), beyond);
    QCOMPARE(errorOf(beyondPath, QStringLiteral("x")),
             QStringLiteral("%1: field 'x': dictionary index 3 is beyond the dictionary's 3 values").arg(beyondPath));

    QByteArray cut = good.bytes;
    cut[good.at + 3] = char(0x05); // the group header claims two groups (4 bytes) where one (2 bytes) is left
    const QString cutPath = write(QStringLiteral("cut.parquet"), cut);
    QCOMPARE(errorOf(cutPath, QStringLiteral("x")),
             QStringLiteral("%1: field 'x': dictionary indices end after 8 values, fewer than the page's levels promise").arg(cutPath));

    QByteArray wide = good.bytes;
    wide[good.at + 2] = char(0x07); // the run's index needs 3 bits, the bit width is 2
    const QString widePath = write(QStringLiteral("wide.parquet"), wide);
    QVERIFY2(errorOf(widePath, QStringLiteral("x")).contains(QStringLiteral("field 'x': dictionary indices are corrupt")),
             qPrintable(errorOf(widePath, QStringLiteral("x"))));
}

// readEpisodeRows, which takes the decoder's rows as they come (no ColumnValues): a row range
// across row groups and pages, and each row it must refuse, named by its frame in the episode.
void TestParquet::readsEpisodeRowsStraightIntoAMatrix()
{
    QTemporaryDir dir;
    for (bool dictionary : {false, true}) {
        Options o;
        o.dictionary = dictionary;
        o.rowsPerGroup = 4;
        o.rowsPerPage = 3;
        const auto file = openColumnarFile(writeSample(dir, QStringLiteral("rows.parquet"), 20, o));
        const QString state = QStringLiteral("observation.state");
        const QString episode = QStringLiteral("episode_7");
        const RowMatrixXf rows = readEpisodeRows(*file, state, 2, 3, 3, episode); // rows 2..4: groups 0 and 1
        QCOMPARE(rows.rows(), Eigen::Index(3));
        for (int r = 0; r < 3; ++r) {
            QCOMPARE(rows(r, 0), float(r + 2));
            QCOMPARE(rows(r, 1), float(-(r + 2) * 2.0));
            QCOMPARE(rows(r, 2), float((r + 2) * 0.25));
        }
        QCOMPARE(readEpisodeRows(*file, state, 11, 0, 3, episode).rows(), Eigen::Index(0));
        auto errorReading = [&](int64_t first, int64_t count, int width, const QString &column) {
            try {
                readEpisodeRows(*file, column, first, count, width, episode);
            } catch (const DataError &e) {
                return e.text();
            }
            return QString();
        };
        const QString prefix = file->path() + QStringLiteral(": trajectory 'episode_7': field 'observation.state': ");
        QCOMPARE(errorReading(2, 8, 3, state), prefix + QStringLiteral("frame 3 holds 0 values, info.json says 3")); // row 5: empty
        QCOMPARE(errorReading(6, 4, 3, state), prefix + QStringLiteral("frame 1, element 1 is null")); // row 7
        QCOMPARE(errorReading(8, 2, 3, state), prefix + QStringLiteral("frame 1 holds null values, info.json says 3")); // row 9
        QCOMPARE(errorReading(2, 2, 2, state), prefix + QStringLiteral("frame 0 holds 3 values, info.json says 2"));
        QVERIFY(errorReading(0, 2, 1, QStringLiteral("task")).endsWith(QStringLiteral("wrong type: BYTE_ARRAY, where info.json promises numbers")));
    }
}

void TestParquet::readsTheRealLerobotFiles()
{
    if (!QDir(kLerobot).exists())
        QSKIP("../shared/data/lerobot-g1 is absent: the real LeRobot parquet files are not checked");
    QFile episodes(kLerobot + QStringLiteral("/meta/episodes.jsonl"));
    QVERIFY(episodes.open(QIODevice::ReadOnly));
    int checked = 0;
    while (!episodes.atEnd()) {
        const QJsonObject e = QJsonDocument::fromJson(episodes.readLine()).object();
        const int index = e.value(QStringLiteral("episode_index")).toInt();
        const int length = e.value(QStringLiteral("length")).toInt();
        const auto file = openColumnarFile(
            kLerobot + QStringLiteral("/data/chunk-000/episode_%1.parquet").arg(index, 6, 10, QLatin1Char('0')));
        QCOMPARE(file->rowCount(), int64_t(length));
        const ColumnValues state = file->readWholeColumn(QStringLiteral("observation.state"));
        QCOMPARE(state.kind, ColumnValues::Kind::Float);
        QCOMPARE(state.rows(), int64_t(length));
        QCOMPARE(state.valueCount(), size_t(length) * 26);
        const ColumnValues frames = file->readWholeColumn(QStringLiteral("frame_index"));
        const ColumnValues episode = file->readWholeColumn(QStringLiteral("episode_index"));
        const ColumnValues time = file->readWholeColumn(QStringLiteral("timestamp"));
        for (int r = 0; r < length; ++r) {
            QCOMPARE(frames.ints[size_t(r)], int64_t(r));
            QCOMPARE(episode.ints[size_t(r)], int64_t(index));
            QVERIFY(std::abs(time.floats[size_t(r)] - r / 30.0) < 1e-4);
        }
        ++checked;
    }
    QCOMPARE(checked, 100);
}

QTEST_GUILESS_MAIN(TestParquet)
#include "tst_parquet.moc"
