// What the refueling and the approach simulations share to write their results
// (examples/refueling_sim.cpp, examples/approach_sim.cpp): the output folder, and one row of
// history.csv, filled in column order with no heap.
#ifndef EXAMPLES_SIM_OUTPUT_HPP
#define EXAMPLES_SIM_OUTPUT_HPP

#include "worldc/numeric.hpp"
#include "worldc/types.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace sim {

// mkdir -p: false if the folder cannot be made.
inline bool make_directories(const std::string& path)
{
    for (std::string::size_type i = 1; i <= path.size(); ++i) {
        if (i == path.size() || path[i] == '/') {
            const std::string prefix = path.substr(0, i);
            if (::mkdir(prefix.c_str(), 0777) != 0 && errno != EEXIST) {
                return false;
            }
        }
    }
    struct stat info;
    return ::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode);
}

// Columns: the number of columns; `program` names the simulation in the message of a row of another
// length (a bug of the simulation, never of its input); `format` prints one value ("%.10g").
template <std::size_t Columns>
class CsvRow {
public:
    CsvRow(const char* program, const char* format) : size_(0), program_(program), format_(format) {}
    void clear() { size_ = 0; }
    void add(double v)
    {
        if (size_ < Columns) {
            values_[size_] = v;
        }
        ++size_;
    }
    void add(const worldc::Vec3& v)
    {
        add(v.x());
        add(v.y());
        add(v.z());
    }
    // Writes the row (none if out is 0); returns the number of values that are not finite.
    long write(std::FILE* out) const
    {
        if (size_ != Columns) {
            std::fprintf(stderr, "%s: internal error: %lu history values for %lu columns\n", program_,
                         static_cast<unsigned long>(size_), static_cast<unsigned long>(Columns));
            std::abort();
        }
        long bad = 0;
        for (std::size_t i = 0; i < size_; ++i) {
            if (!worldc::is_finite(values_[i])) {
                ++bad;
            }
            if (out != 0) {
                if (i > 0) {
                    std::fputc(',', out);
                }
                std::fprintf(out, format_, values_[i]);
            }
        }
        if (out != 0) {
            std::fputc('\n', out);
        }
        return bad;
    }

private:
    double values_[Columns];
    std::size_t size_;
    const char* program_;
    const char* format_;
};

}  // namespace sim

#endif  // EXAMPLES_SIM_OUTPUT_HPP
