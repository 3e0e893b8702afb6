#include "editconflictdialog.h"

#include <QPushButton>

namespace failurespot {

namespace {

QString describe(const Annotation &a)
{
    QString text = a.outcome ? outcomeName(*a.outcome) : EditConflictDialog::tr("an unfinished label");
    if (a.tDev >= 0)
        text += EditConflictDialog::tr(", t_dev %1").arg(a.tDev);
    if (a.tRec >= 0)
        text += EditConflictDialog::tr(", t_rec %1").arg(a.tRec);
    return text;
}

} // namespace

EditConflictDialog::EditConflictDialog(const QString &trajectory, const Annotation &mine, const QString &theirs, QWidget *parent)
    : QMessageBox(QMessageBox::Question, tr("Which label of %1 stays?").arg(trajectory),
                  tr("While the database was unreachable you changed %1 to: %2.\n\nMeanwhile %3.\n\n"
                     "Save yours over it, or keep the newer change and drop yours?")
                      .arg(trajectory, describe(mine), theirs),
                  QMessageBox::NoButton, parent)
{
    setObjectName(QStringLiteral("conflictDialog"));
    setAttribute(Qt::WA_DeleteOnClose);
    m_keepMine = addButton(tr("Save mine"), QMessageBox::AcceptRole);
    addButton(tr("Keep theirs"), QMessageBox::RejectRole);
}

bool EditConflictDialog::keepsMine() const
{
    return clickedButton() == m_keepMine;
}

} // namespace failurespot
