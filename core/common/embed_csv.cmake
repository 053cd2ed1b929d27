# Turns a data CSV into a C++ array at configure time, so that the executable carries its data and
# never reads the file at run time (users have only the binary). The CSVs, with their source lines,
# stay the facts of record (core/spectral/data/, core/sky/analytic/data/).
#   skyrender_embed_csv(CSV ARRAY_NAME OUT_VAR [ROW_LABELS L0 L1 ...])
# Data rows are the lines that start with a digit, or with one of ROW_LABELS followed by a comma;
# a row label becomes its index (the Hosek-Wilkie channel X, Y, Z -> 0, 1, 2), so that every cell
# is a number. The header is the first line that starts with a lower-case letter.
function(skyrender_embed_csv csv_file array_prefix out_var)
  cmake_parse_arguments(ARG "" "" "ROW_LABELS" ${ARGN})
  # Only the data rows: the comment lines hold '[' which would break CMake's list splitting.
  set(_row_regex "^[0-9]")
  if(ARG_ROW_LABELS)
    list(JOIN ARG_ROW_LABELS "|" _labels)
    set(_row_regex "^(${_labels}),")
  endif()
  file(STRINGS ${csv_file} _lines REGEX "${_row_regex}")
  set(_rows "")
  set(_count 0)
  foreach(_line ${_lines})
    set(_index 0)
    foreach(_label ${ARG_ROW_LABELS})
      string(REGEX REPLACE "^${_label}," "${_index}," _line "${_line}")
      math(EXPR _index "${_index} + 1")
    endforeach()
    string(REPLACE "," ", " _vals "${_line}")
    string(APPEND _rows "    {${_vals}},\n")
    math(EXPR _count "${_count} + 1")
  endforeach()
  file(STRINGS ${csv_file} _header REGEX "^[a-z]")
  string(REPLACE "," ";" _cols "${_header}")
  list(LENGTH _cols _ncols)
  set(_labels_note "")
  if(ARG_ROW_LABELS)
    list(JOIN ARG_ROW_LABELS ", " _label_list)
    set(_labels_note " (first column: the index of ${_label_list})")
  endif()
  set(${out_var} "// from ${array_prefix}: columns ${_header}${_labels_note}\ninline constexpr int ${array_prefix}_rows = ${_count};\ninline constexpr double ${array_prefix}[${_count}][${_ncols}] = {\n${_rows}};\n" PARENT_SCOPE)
endfunction()
