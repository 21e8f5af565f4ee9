// Binary I/O of plain data for restart files: what is written is read back
// bit for bit, so that a resumed run continues as the uninterrupted one.
#pragma once

#include <deal.II/lac/vector.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace surfin
{
  namespace base
  {
    template <typename T>
    void
    write_binary(std::ostream &out, const T &value)
    {
      static_assert(std::is_trivially_copyable<T>::value, "plain data only");
      out.write(reinterpret_cast<const char *>(&value), sizeof(T));
    }

    /// The size, then the entries.
    template <typename T>
    void
    write_binary(std::ostream &out, const std::vector<T> &values)
    {
      static_assert(std::is_trivially_copyable<T>::value, "plain data only");
      write_binary(out, static_cast<std::uint64_t>(values.size()));
      out.write(reinterpret_cast<const char *>(values.data()),
                values.size() * sizeof(T));
    }

    inline void
    write_binary(std::ostream &out, const std::string &text)
    {
      write_binary(out, std::vector<char>(text.begin(), text.end()));
    }

    inline void
    write_binary(std::ostream &out, const dealii::Vector<double> &values)
    {
      write_binary(out, std::vector<double>(values.begin(), values.end()));
    }

    template <typename T>
    void
    read_binary(std::istream &in, T &value)
    {
      static_assert(std::is_trivially_copyable<T>::value, "plain data only");
      in.read(reinterpret_cast<char *>(&value), sizeof(T));
    }

    template <typename T>
    void
    read_binary(std::istream &in, std::vector<T> &values)
    {
      static_assert(std::is_trivially_copyable<T>::value, "plain data only");
      std::uint64_t size = 0;
      read_binary(in, size);
      if (!in)
        return;
      values.resize(size);
      in.read(reinterpret_cast<char *>(values.data()), size * sizeof(T));
    }

    inline void
    read_binary(std::istream &in, std::string &text)
    {
      std::vector<char> chars;
      read_binary(in, chars);
      text.assign(chars.begin(), chars.end());
    }

    inline void
    read_binary(std::istream &in, dealii::Vector<double> &values)
    {
      std::vector<double> data;
      read_binary(in, data);
      values.reinit(data.size());
      std::copy(data.begin(), data.end(), values.begin());
    }

    /// Output records (time, file name) of a .pvd file.
    using OutputRecords = std::vector<std::pair<double, std::string>>;

    inline void
    write_binary(std::ostream &out, const OutputRecords &records)
    {
      write_binary(out, static_cast<std::uint64_t>(records.size()));
      for (const auto &[time, name] : records)
        {
          write_binary(out, time);
          write_binary(out, name);
        }
    }

    inline void
    read_binary(std::istream &in, OutputRecords &records)
    {
      std::uint64_t size = 0;
      read_binary(in, size);
      records.resize(size);
      for (auto &[time, name] : records)
        {
          read_binary(in, time);
          read_binary(in, name);
        }
    }

    /**
     * Write the restart file @p file: the word @p magic (the layout's
     * version), then what @p write puts into the stream. Written to a
     * temporary file and renamed, so that an interrupted write never
     * destroys the previous restart file.
     */
    inline void
    write_restart_file(const std::string                         &file,
                       const std::uint64_t                        magic,
                       const std::function<void(std::ostream &)> &write)
    {
      {
        std::ofstream out(file + ".tmp", std::ios::binary);
        write_binary(out, magic);
        write(out);
        if (!out)
          throw std::runtime_error("cannot write the restart file " + file);
      }
      std::rename((file + ".tmp").c_str(), file.c_str());
    }

    /// Open the restart file @p file and check that it starts with
    /// @p magic; an error naming the file and @p program otherwise.
    inline std::ifstream
    open_restart_file(const std::string  &file,
                      const std::uint64_t magic,
                      const std::string  &program)
    {
      std::ifstream in(file, std::ios::binary);
      std::uint64_t found = 0;
      read_binary(in, found);
      if (!in || found != magic)
        throw std::runtime_error("the file " + file + " is not a " + program +
                                 " restart file of this version");
      return in;
    }
  } // namespace base
} // namespace surfin
