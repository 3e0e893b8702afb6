#pragma once

#include "modes/permodemetrics.h"
#include "store/failuretaxonomy.h"

#include <QWidget>

#include <vector>

class QLabel;
class QTableWidget;

namespace failurespot {

// The current model per failure mode (inspection mode): how many, how many detected, how late,
// and the timestamp AUROC of that mode against every success; above it, what discovery found.
class ModeTable : public QWidget
{
    Q_OBJECT

public:
    explicit ModeTable(QWidget *parent = nullptr);

    void setMetrics(const std::vector<ModeMetrics> &metrics, const QString &summary);
    QTableWidget *table() const { return m_table; }
    void setTaxonomy(const FailureTaxonomy &taxonomy); // the names the mode column shows

private:
    QLabel *m_summary;
    QTableWidget *m_table;
    FailureTaxonomy m_taxonomy = FailureTaxonomy::builtIn();
};

} // namespace failurespot
