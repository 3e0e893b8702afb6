#pragma once

#include "store/annotation.h"

#include <QMessageBox>

class QAbstractButton;

namespace failurespot {

// Asks which label of a trajectory stays when an edit made during an outage met a newer change:
// the annotator's version against `theirs` ("alice changed it to failure, t_dev 30 at 14:02").
class EditConflictDialog : public QMessageBox
{
    Q_OBJECT

public:
    EditConflictDialog(const QString &trajectory, const Annotation &mine, const QString &theirs, QWidget *parent);

    // After finished(): true when the annotator chose to save their own version.
    bool keepsMine() const;

private:
    QAbstractButton *m_keepMine = nullptr;
};

} // namespace failurespot
