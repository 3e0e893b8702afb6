#pragma once

#include <QList>
#include <QObject>

namespace failurespot {

class FeaturesPanel;
class ScorePanel;

// Keeps the features panel's time columns exactly above the score chart's plot area, so
// timestamp t is at the same x in both and the two playheads are one line, and its grid at the
// chart's time ticks. Whatever moves the plot area is followed: the chart's own layout (the
// width of its axis labels, the legend), its zoom, either panel's size, the splitter.
class FeaturesAlignment : public QObject
{
    Q_OBJECT

public:
    FeaturesAlignment(ScorePanel *score, FeaturesPanel *features, QObject *parent = nullptr);

    void align();

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void scheduleAlign();
    // Where the chart's time axis puts its ticks and grid lines, in timestamps.
    QList<double> timeTicks() const;

    ScorePanel *m_score;
    FeaturesPanel *m_features;
    bool m_scheduled = false;
};

} // namespace failurespot
