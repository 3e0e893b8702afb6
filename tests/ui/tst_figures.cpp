#include "figures.h"

#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <functional>

using namespace failurespot;

// Each bad-input row is a call that must fail; a function keeps the rows uniform across figures.
using RenderFn = std::function<bool(const QString &, QString *)>;
Q_DECLARE_METATYPE(RenderFn)

namespace {

// The paper's sweep: 15 levels; a later alarm (larger alpha) trades accuracy for onset.
std::vector<TradeoffSeries> sampleTradeoff()
{
    std::vector<TradeoffSeries> series;
    const QStringList methods{QStringLiteral("FailureSpot-MLP"), QStringLiteral("LogpZO"),
                              QStringLiteral("ActProbe")};
    for (int m = 0; m < methods.size(); ++m) {
        TradeoffSeries s{methods[m], {}, {}, {}};
        for (int i = 0; i < 15; ++i) {
            const double alpha = 0.02 + i * (0.9 - 0.02) / 14.0;
            s.alphas.push_back(alpha);
            s.detectedOnset.push_back(0.75 - 0.55 * alpha - 0.05 * m);
            s.balancedAccuracy.push_back(0.82 - 0.08 * m - 0.25 * (alpha - 0.25) * (alpha - 0.25));
        }
        series.push_back(std::move(s));
    }
    return series;
}

Heatmap sampleHeatmap()
{
    Heatmap h;
    h.title = QStringLiteral("Timestamp AUROC on unseen tasks");
    h.rowAxis = QStringLiteral("Pretraining trajectories");
    h.columnAxis = QStringLiteral("Timestamp annotation budget");
    for (int r = 20; r <= 80; r += 10)
        h.rowLabels << QStringLiteral("%1%").arg(r);
    for (int c = 0; c <= 20; c += 5)
        h.columnLabels << QStringLiteral("%1%").arg(c);
    for (int r = 0; r < h.rowLabels.size(); ++r) {
        std::vector<double> row;
        for (int c = 0; c < h.columnLabels.size(); ++c)
            row.push_back(0.62 + 0.01 * r + 0.045 * c - 0.001 * c * c);
        h.values.push_back(row);
    }
    h.values[0][0] = NAN; // a configuration that was not run
    return h;
}

std::vector<ScoreCurve> sampleCurves(int count)
{
    std::vector<ScoreCurve> curves;
    for (int k = 0; k < count; ++k) {
        ScoreCurve c;
        c.title = QStringLiteral("\u03c0\u2080 trajectory %1").arg(k + 1);
        const int n = 120 + 30 * k, onset = 70 + 10 * k;
        for (int t = 0; t < n; ++t) {
            const double rise = 1.0 / (1.0 + std::exp(-(t - onset + 6) / 4.0));
            c.scores.push_back(0.08 + 0.03 * std::sin(t * 0.7) + 0.8 * rise);
            c.band.push_back(0.45 + 0.1 * std::exp(-t / 30.0));
        }
        c.annotatedOnset = onset;
        for (int t = 0; t < n && c.detectedOnset < 0; ++t)
            if (c.scores[t] >= c.band[t])
                c.detectedOnset = t;
        curves.push_back(std::move(c));
    }
    return curves;
}

int distinctColours(const QImage &image)
{
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2)
            colours.insert(image.pixel(x, y));
    return static_cast<int>(colours.size());
}

bool hasPixel(const QImage &image, const std::function<bool(const QColor &)> &match)
{
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2)
            if (match(QColor(image.pixel(x, y))))
                return true;
    return false;
}

} // namespace

class TestFigures : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase();
    void rendersTradeoff();
    void rendersHeatmap();
    void rendersScoreCurves();
    void rejectsBadInput_data();
    void rejectsBadInput();

private:
    // Set FS_FIGURE_SAMPLES to a folder to keep the PNGs for a look.
    QString outputPath(const QString &name) const;
    QImage checkImage(const QString &path, const QSize &logical);

    QTemporaryDir m_dir;
};

void TestFigures::initTestCase()
{
    QVERIFY(m_dir.isValid());
    QVERIFY(ensureFigureApplication());
}

QString TestFigures::outputPath(const QString &name) const
{
    const QString samples = qEnvironmentVariable("FS_FIGURE_SAMPLES");
    return QDir(samples.isEmpty() ? m_dir.path() : samples).filePath(name);
}

QImage TestFigures::checkImage(const QString &path, const QSize &logical)
{
    const QFileInfo info(path);
    if (!info.exists() || info.size() == 0)
        return {};
    QImage image(path);
    if (image.size() != logical * kFigurePixelRatio)
        return {};
    return image;
}

void TestFigures::rendersTradeoff()
{
    const QString path = outputPath(QStringLiteral("tradeoff.png"));
    QString error;
    QVERIFY2(renderTradeoffFigure(sampleTradeoff(), 0.55, QString(), path, &error),
             qPrintable(error));
    const QImage image = checkImage(path, kFigureSize);
    QVERIFY(!image.isNull());
    QVERIFY(distinctColours(image) > 20);
    // The ground-truth onset line is the paper's blue.
    QVERIFY(hasPixel(image, [](const QColor &c) { return c.blue() > 150 && c.red() < 60; }));
}

void TestFigures::rendersHeatmap()
{
    const QString path = outputPath(QStringLiteral("data_scaling.png"));
    QString error;
    QVERIFY2(renderHeatmap(sampleHeatmap(), path, &error), qPrintable(error));
    const QImage image = checkImage(path, kFigureSize);
    QVERIFY(!image.isNull());
    QVERIFY(distinctColours(image) > 20);
    // The top of the scale is a dark green.
    QVERIFY(hasPixel(image, [](const QColor &c) {
        return c.green() < 90 && c.green() > c.red() + 40 && c.green() > c.blue() + 10;
    }));
}

void TestFigures::rendersScoreCurves()
{
    const QString path = outputPath(QStringLiteral("first_failure.png"));
    QString error;
    QVERIFY2(renderScoreCurves(sampleCurves(3), path, &error), qPrintable(error));
    const QImage image = checkImage(path, scoreCurvesFigureSize(3));
    QVERIFY(!image.isNull());
    // Two columns: a third curve opens a second row, a fourth fills it.
    QVERIFY(scoreCurvesFigureSize(3).height() > scoreCurvesFigureSize(2).height());
    QCOMPARE(scoreCurvesFigureSize(3), scoreCurvesFigureSize(4));
    QVERIFY(distinctColours(image) > 20);
    // The detected onset's red circle.
    QVERIFY(hasPixel(image, [](const QColor &c) { return c.red() > 180 && c.green() < 70; }));
}

void TestFigures::rejectsBadInput_data()
{
    QTest::addColumn<RenderFn>("render");
    using Render = RenderFn;

    QTest::newRow("tradeoff-no-series") << Render([](const QString &p, QString *e) {
        return renderTradeoffFigure({}, 0.5, QString(), p, e);
    });
    QTest::newRow("tradeoff-empty-series") << Render([](const QString &p, QString *e) {
        return renderTradeoffFigure({TradeoffSeries{QStringLiteral("x"), {}, {}, {}}}, 0.5,
                                    QString(), p, e);
    });
    QTest::newRow("tradeoff-mismatched") << Render([](const QString &p, QString *e) {
        auto series = sampleTradeoff();
        series[1].balancedAccuracy.pop_back();
        return renderTradeoffFigure(series, 0.5, QString(), p, e);
    });
    QTest::newRow("tradeoff-mismatched-alphas") << Render([](const QString &p, QString *e) {
        auto series = sampleTradeoff();
        series[0].alphas.push_back(0.95);
        return renderTradeoffFigure(series, 0.5, QString(), p, e);
    });
    QTest::newRow("heatmap-empty") << Render([](const QString &p, QString *e) {
        return renderHeatmap(Heatmap{}, p, e);
    });
    QTest::newRow("heatmap-short-row") << Render([](const QString &p, QString *e) {
        Heatmap h = sampleHeatmap();
        h.values[3].pop_back();
        return renderHeatmap(h, p, e);
    });
    QTest::newRow("heatmap-missing-row") << Render([](const QString &p, QString *e) {
        Heatmap h = sampleHeatmap();
        h.values.pop_back();
        return renderHeatmap(h, p, e);
    });
    QTest::newRow("curves-none") << Render([](const QString &p, QString *e) {
        return renderScoreCurves({}, p, e);
    });
    QTest::newRow("curves-empty-scores") << Render([](const QString &p, QString *e) {
        return renderScoreCurves({ScoreCurve{}}, p, e);
    });
    QTest::newRow("curves-band-mismatch") << Render([](const QString &p, QString *e) {
        auto curves = sampleCurves(2);
        curves[1].band.pop_back();
        return renderScoreCurves(curves, p, e);
    });
    QTest::newRow("curves-onset-out-of-range") << Render([](const QString &p, QString *e) {
        auto curves = sampleCurves(1);
        curves[0].detectedOnset = static_cast<int>(curves[0].scores.size());
        return renderScoreCurves(curves, p, e);
    });
}

void TestFigures::rejectsBadInput()
{
    QFETCH(RenderFn, render);
    const QString path =
        m_dir.filePath(QString::fromLatin1(QTest::currentDataTag()) + QStringLiteral(".png"));
    QString error;
    QVERIFY(!render(path, &error));
    QVERIFY(!error.isEmpty());
    QVERIFY(!QFileInfo::exists(path));
}

QTEST_MAIN(TestFigures)
#include "tst_figures.moc"
