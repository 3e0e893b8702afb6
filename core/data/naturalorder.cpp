#include "naturalorder.h"

#include <algorithm>

namespace failurespot {

namespace {

// Compares the digit runs a[i..ie) and b[j..je) by numeric value without overflowing.
int compareDigitRuns(const QString &a, qsizetype i, qsizetype ie, const QString &b, qsizetype j,
                     qsizetype je)
{
    while (i < ie - 1 && a[i] == u'0')
        ++i;
    while (j < je - 1 && b[j] == u'0')
        ++j;
    if (ie - i != je - j)
        return ie - i < je - j ? -1 : 1;
    for (; i < ie; ++i, ++j) {
        if (a[i] != b[j])
            return a[i] < b[j] ? -1 : 1;
    }
    return 0;
}

} // namespace

bool naturalLess(const QString &a, const QString &b)
{
    qsizetype i = 0;
    qsizetype j = 0;
    while (i < a.size() && j < b.size()) {
        if (a[i].isDigit() && b[j].isDigit()) {
            qsizetype ie = i;
            qsizetype je = j;
            while (ie < a.size() && a[ie].isDigit())
                ++ie;
            while (je < b.size() && b[je].isDigit())
                ++je;
            if (int c = compareDigitRuns(a, i, ie, b, j, je); c != 0)
                return c < 0;
            i = ie;
            j = je;
            continue;
        }
        if (a[i] != b[j])
            return a[i] < b[j];
        ++i;
        ++j;
    }
    if (a.size() - i != b.size() - j)
        return a.size() - i < b.size() - j;
    return a < b;
}

void sortNaturally(QStringList &names)
{
    std::stable_sort(names.begin(), names.end(), naturalLess);
}

} // namespace failurespot
