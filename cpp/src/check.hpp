// Configuration-time checks shared by every validate(): each throws ConfigError naming the
// field and the bad value. Not installed; not for the per-tick path.
#pragma once

#include <Eigen/Core>
#include <string>

#include "neurocore/config_error.hpp"

namespace neurocore::check {

std::string format(double v);
std::string format(const Eigen::MatrixXd& m);

[[noreturn]] void fail(const std::string& field, const std::string& requirement,
                       const std::string& value);

void finite(const std::string& field, double v);
void positive(const std::string& field, double v);      // finite and > 0
void nonnegative(const std::string& field, double v);   // finite and >= 0
void positive_or_inf(const std::string& field, double v);  // > 0, +inf allowed (a bound "off")
void finite(const std::string& field, const Eigen::MatrixXd& m);
void positive(const std::string& field, const Eigen::MatrixXd& m);     // every entry
void nonnegative(const std::string& field, const Eigen::MatrixXd& m);  // every entry
void positive_or_inf(const std::string& field, const Eigen::MatrixXd& m);
void square(const std::string& field, const Eigen::MatrixXd& m, Eigen::Index n);
void symmetric(const std::string& field, const Eigen::MatrixXd& m);
void positive_definite(const std::string& field, const Eigen::MatrixXd& m);      // sym. and > 0
void positive_semidefinite(const std::string& field, const Eigen::MatrixXd& m);  // sym. and >= 0
void hurwitz(const std::string& field, const Eigen::MatrixXd& m);

}  // namespace neurocore::check
