#pragma once

#include "parquet/columnarfile.h"
#include "trajectory.h"

namespace failurespot {

// One episode's rows [first, first + count) of a per-frame column of a LeRobot data file, read
// one row group at a time (only the row groups that hold them). Every row must hold `width`
// numbers (a scalar column has width 1); a null, a short row or a non-numeric column is a
// DataError naming the file, the episode and the column.
RowMatrixXf readEpisodeRows(const parquet::ColumnarFile &file, const QString &column, int64_t first,
                            int64_t count, int width, const QString &episode);

// The same for a scalar column, as doubles.
std::vector<double> readEpisodeScalars(const parquet::ColumnarFile &file, const QString &column,
                                       int64_t first, int64_t count, const QString &episode);

// The bytes of one row of a binary column (an image feature's PNG/JPEG), or of the `bytes`
// field of a struct column as the HuggingFace Image feature writes it.
QByteArray readEpisodeBytes(const parquet::ColumnarFile &file, const QString &column, int64_t row,
                            const QString &episode);

} // namespace failurespot
