#pragma once

#include "chunkpagereader.h"
#include "columnsink.h"
#include "parquetmetadata.h"

#include <QString>

namespace failurespot::parquet {

// Where a leaf column sits in the schema: its levels decide which slots are values, nulls or
// list boundaries.
struct LeafColumn
{
    QString name;              // the top-level field it belongs to
    QStringList path;          // path_in_schema
    PhysicalType type = PhysicalType::Int32;
    int maxDefinition = 0;
    int maxRepetition = 0;
    int repeatedDefinition = 0; // definition level of the (one) repeated node; 0 without one
    int index = 0;             // position among the leaves = column chunk index in a row group
};

// Decodes the pages of one column chunk, read one at a time by `pages` (dictionary page
// first), handing its `rows` rows to `sink` as each data page is decoded: a page's levels and
// values are walked side by side, so neither is held beyond the page's own bytes. Supports data
// pages v1 and v2, PLAIN and dictionary (RLE_DICTIONARY, PLAIN_DICTIONARY) values, RLE levels,
// and the codecs of parquetcodec.h. Throws DataError naming `file` and the column.
void decodeColumnChunk(const QString &file, const LeafColumn &leaf, const ColumnChunk &chunk, ChunkPageReader &pages,
                       int64_t rows, ColumnSink &sink);

} // namespace failurespot::parquet
