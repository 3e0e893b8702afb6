#pragma once

#include "store/failuretaxonomy.h"

#include <QDialog>

#include <functional>

class QLabel;
class QPushButton;
class QTableWidget;

namespace failurespot {

// One edit of the taxonomy, as the dialog asks for it.
struct ModeChange
{
    enum Kind { Add, Rename, Retire, Restore };
    Kind kind = Add;
    QString id;
    QString name;         // Add, Rename
    QString description;  // Add
};

// The open database's failure modes, editable: add, rename, retire, restore. A view: `apply`
// writes each change (WorkbenchController::changeMode) and returns the error text, empty on
// success; the table follows setTaxonomy, which the owner calls with the stored taxonomy after
// every change, its own or another annotator's.
class ModesDialog : public QDialog
{
    Q_OBJECT

public:
    using Apply = std::function<QString(const ModeChange &)>;
    ModesDialog(const FailureTaxonomy &taxonomy, Apply apply, QWidget *parent = nullptr);

    void setTaxonomy(const FailureTaxonomy &taxonomy);
    QTableWidget *table() const { return m_table; }
    QString selectedMode() const;
    // The dialog's edits without their input dialogs (the buttons ask, then call these).
    bool request(const ModeChange &change);

private:
    void askToAdd();
    void askToRename();
    void toggleRetired();
    void updateButtons();

    FailureTaxonomy m_taxonomy;
    Apply m_apply;
    QTableWidget *m_table;
    QPushButton *m_rename;
    QPushButton *m_retire;
    QLabel *m_error;
};

} // namespace failurespot
