/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | efaDemFoam: CFD-DEM of the Erosion Function
   \\    /   O peration     | Apparatus, built on OpenFOAM v1912
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of efaDemFoam, distributed under the terms of the GNU
    General Public License version 3 or later (see LICENSE), as OpenFOAM.

Description
    The member functions of erosionCurveFit (see erosionCurveFit.H).
    Over 500 lines: one class, the fit of paper Eq. 2 (its residual
    functor, the data checks and the bounds on tau_c, the bounded
    Levenberg-Marquardt fit with its error estimates, the accessors); a
    split would only scatter one class's member functions over files.

\*---------------------------------------------------------------------------*/

#include "erosionCurveFit.H"
#include "error.H"
#include "labelList.H"
#include "SortableList.H"
#include "DynamicList.H"

#include <Eigen/Dense>
#include <unsupported/Eigen/NonLinearOptimization>

#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * * Static Data * * * * * * * * * * * * * * * * //

constexpr Foam::label Foam::erosionCurveFit::nParameters;

const Foam::Enum<Foam::erosionCurveFit::residualType>
Foam::erosionCurveFit::residualTypeNames
({
    { residualType::log, "log" },
    { residualType::linear, "linear" },
});


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Residuals of the erosion law and their Jacobian, in the parameters
//  (tau_c, k, theta) and in the feasible variables q = (s, a, b) with
//  tau_c = tauLow + (tauHigh - tauLow)/(1 + exp(-s)), k = exp(a),
//  theta = exp(b): tau_c between the largest non-eroding stress below the
//  eroding points and the smallest eroding stress
struct erosionLawFunctor
{
    typedef double Scalar;
    enum
    {
        InputsAtCompileTime = Eigen::Dynamic,
        ValuesAtCompileTime = Eigen::Dynamic
    };
    typedef Eigen::VectorXd InputType;
    typedef Eigen::VectorXd ValueType;
    typedef Eigen::MatrixXd JacobianType;

    const Eigen::VectorXd& tau;
    const Eigen::VectorXd& rate;
    const double tauLow;
    const double tauHigh;
    const bool logResidual;

    erosionLawFunctor
    (
        const Eigen::VectorXd& tau,
        const Eigen::VectorXd& rate,
        const double tauLow,
        const double tauHigh,
        const bool logResidual
    )
    :
        tau(tau),
        rate(rate),
        tauLow(tauLow),
        tauHigh(tauHigh),
        logResidual(logResidual)
    {}

    int inputs() const
    {
        return 3;
    }

    int values() const
    {
        return static_cast<int>(tau.size());
    }

    //- Parameters (tau_c, k, theta) from q
    Eigen::Vector3d parameters(const Eigen::VectorXd& q) const
    {
        return Eigen::Vector3d
        (
            tauLow + (tauHigh - tauLow)/(1.0 + std::exp(-q(0))),
            std::exp(q(1)),
            std::exp(q(2))
        );
    }

    //- Residuals at the parameters p
    void residuals(const Eigen::Vector3d& p, Eigen::VectorXd& r) const
    {
        for (Eigen::Index i = 0; i < tau.size(); ++i)
        {
            const double d = tau(i) - p(0);
            r(i) =
                logResidual
              ? std::log(p(1)) + p(2)*std::log(d) - std::log(rate(i))
              : p(1)*std::pow(d, p(2)) - rate(i);
        }
    }

    //- Jacobian dr/dp at the parameters p
    void jacobian(const Eigen::Vector3d& p, Eigen::MatrixXd& J) const
    {
        for (Eigen::Index i = 0; i < tau.size(); ++i)
        {
            const double d = tau(i) - p(0);
            const double lnd = std::log(d);
            if (logResidual)
            {
                J(i, 0) = -p(2)/d;
                J(i, 1) = 1.0/p(1);
                J(i, 2) = lnd;
            }
            else
            {
                const double m = p(1)*std::pow(d, p(2));
                J(i, 0) = -p(2)*m/d;
                J(i, 1) = m/p(1);
                J(i, 2) = m*lnd;
            }
        }
    }

    int operator()(const Eigen::VectorXd& q, Eigen::VectorXd& r) const
    {
        residuals(parameters(q), r);
        return 0;
    }

    int df(const Eigen::VectorXd& q, Eigen::MatrixXd& Jq) const
    {
        const Eigen::Vector3d p(parameters(q));
        jacobian(p, Jq);
        // chain rule dp/dq: diagonal
        const double sigma = (p(0) - tauLow)/(tauHigh - tauLow);
        Jq.col(0) *= (tauHigh - tauLow)*sigma*(1.0 - sigma);
        Jq.col(1) *= p(1);
        Jq.col(2) *= p(2);
        return 0;
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::erosionCurveFit::checkAndBound()
{
    if (tau_.size() != rate_.size() || upperBound_.size() != rate_.size())
    {
        FatalErrorInFunction
            << tau_.size() << " stresses but " << rate_.size()
            << " erosion rates and " << upperBound_.size() << " bound flags"
            << exit(FatalError);
    }
    if (!(thresholdRate_ > 0))
    {
        FatalErrorInFunction
            << "the threshold rate must be positive, not " << thresholdRate_
            << exit(FatalError);
    }
    forAll(tau_, i)
    {
        if (!std::isfinite(tau_[i]) || tau_[i] < 0)
        {
            FatalErrorInFunction
                << "point " << i << ": shear stress must be finite and >= 0,"
                << " not " << tau_[i] << exit(FatalError);
        }
        if (!std::isfinite(rate_[i]) || rate_[i] < 0)
        {
            FatalErrorInFunction
                << "point " << i << ": erosion rate must be finite and >= 0,"
                << " not " << rate_[i] << exit(FatalError);
        }
        if (upperBound_[i] && !(rate_[i] > 0))
        {
            FatalErrorInFunction
                << "point " << i << ": an upper bound of the erosion rate"
                << " must be > 0, not " << rate_[i] << exit(FatalError);
        }
    }

    nEroding_ = 0;
    nBounds_ = 0;
    tauCUpper_ = -1;
    scalar tauMaxAll = 0;
    forAll(tau_, i)
    {
        tauMaxAll = max(tauMaxAll, tau_[i]);
        if (upperBound_[i])
        {
            ++nBounds_;
        }
        else if (rate_[i] > 0)
        {
            tauCUpper_ =
                nEroding_ == 0 ? tau_[i] : min(tauCUpper_, tau_[i]);
            ++nEroding_;
        }
    }

    tauCLower_ = 0;
    if (nEroding_ == 0)
    {
        // tau_c lies above every stress tested
        tauCLower_ = tauMaxAll;
        return;
    }
    forAll(tau_, i)
    {
        // Measured zeros and rate bounds: no erosion seen
        if ((upperBound_[i] || rate_[i] == 0) && tau_[i] < tauCUpper_)
        {
            tauCLower_ = max(tauCLower_, tau_[i]);
        }
    }
}


void Foam::erosionCurveFit::fit()
{
    if (nEroding_ == 0)
    {
        message_ =
            "no eroding point: no fit; tau_c > "
          + std::to_string(tauCLower_) + " Pa (the largest stress tested)";
        return;
    }
    if (nEroding_ < nParameters)
    {
        message_ =
            std::to_string(nEroding_) + " eroding point(s), fewer than the "
          + std::to_string(nParameters) + " parameters: no fit; "
          + std::to_string(tauCLower_) + " Pa <= tau_c < "
          + std::to_string(tauCUpper_) + " Pa";
        return;
    }

    Eigen::VectorXd tauE(nEroding_);
    Eigen::VectorXd rateE(nEroding_);
    {
        label j = 0;
        forAll(tau_, i)
        {
            if (!upperBound_[i] && rate_[i] > 0)
            {
                tauE(j) = tau_[i];
                rateE(j) = rate_[i];
                ++j;
            }
        }
    }

    const bool logResidual = (residual_ == residualType::log);
    erosionLawFunctor functor
    (
        tauE, rateE, tauCLower_, tauCUpper_, logResidual
    );

    // Start: scan tau_c over (tau_low, tau_min); k and theta from the linear
    // least-squares fit of ln(rate) = ln(k) + theta ln(tau - tau_c)
    const int nScan = 50;
    double bestCost = std::numeric_limits<double>::max();
    Eigen::Vector3d start(0.5*(tauCLower_ + tauCUpper_), 1, 1);
    Eigen::VectorXd r(nEroding_);
    for (int j = 0; j < nScan; ++j)
    {
        const double tauC =
            tauCLower_ + (tauCUpper_ - tauCLower_)*(j + 0.5)/nScan;
        Eigen::MatrixXd A(nEroding_, 2);
        A.col(0).setOnes();
        A.col(1) = (tauE.array() - tauC).log().matrix();
        const Eigen::Vector2d c =
            A.colPivHouseholderQr().solve(rateE.array().log().matrix());
        if (!std::isfinite(c(0)) || !std::isfinite(c(1)) || !(c(1) > 0))
        {
            continue;
        }
        const Eigen::Vector3d p(tauC, std::exp(c(0)), c(1));
        functor.residuals(p, r);
        const double cost = r.squaredNorm();
        if (cost < bestCost)
        {
            bestCost = cost;
            start = p;
        }
    }

    Eigen::VectorXd q(3);
    q(0) =
        -std::log((tauCUpper_ - tauCLower_)/(start(0) - tauCLower_) - 1.0);
    q(1) = std::log(start(1));
    q(2) = std::log(start(2));

    Eigen::LevenbergMarquardt<erosionLawFunctor> lm(functor);
    lm.parameters.maxfev = 2000;
    lm.parameters.ftol = 1e-14;
    lm.parameters.xtol = 1e-14;
    const Eigen::LevenbergMarquardtSpace::Status status = lm.minimize(q);
    lmStatus_ = static_cast<int>(status);

    if (status == Eigen::LevenbergMarquardtSpace::ImproperInputParameters)
    {
        message_ = "Levenberg-Marquardt: improper input; no fit";
        return;
    }

    const Eigen::Vector3d p(functor.parameters(q));
    if (!p.allFinite())
    {
        message_ = "Levenberg-Marquardt diverged; no fit";
        return;
    }

    tauC_ = p(0);
    k_ = p(1);
    theta_ = p(2);
    fitted_ = true;

    functor.residuals(p, r);
    rmsResidual_ = std::sqrt(r.squaredNorm()/nEroding_);
    {
        double sum = 0;
        for (Eigen::Index i = 0; i < tauE.size(); ++i)
        {
            sum += sqr(rate(tauE(i), tauC_, k_, theta_) - rateE(i));
        }
        rmsRateResidual_ = std::sqrt(sum/nEroding_);
    }

    if (status == Eigen::LevenbergMarquardtSpace::TooManyFunctionEvaluation)
    {
        message_ = "Levenberg-Marquardt stopped at its evaluation limit; ";
    }

    // The rate bounds against the fitted law
    forAll(tau_, i)
    {
        if (upperBound_[i] && rate(tau_[i], tauC_, k_, theta_) > rate_[i])
        {
            ++nBoundsViolated_;
        }
    }
    if (nBoundsViolated_)
    {
        message_ +=
            "the fitted law exceeds " + std::to_string(nBoundsViolated_)
          + " of the " + std::to_string(nBounds_) + " rate bound(s); ";
    }

    const label dof = nEroding_ - nParameters;
    if (dof == 0)
    {
        message_ +=
            "3 eroding points for 3 parameters: the law interpolates them,"
            " no standard errors";
        return;
    }

    // Covariance s^2 (J^T J)^-1 in (tau_c, k, theta)
    Eigen::MatrixXd J(nEroding_, 3);
    functor.jacobian(p, J);
    const Eigen::Matrix3d JtJ = J.transpose()*J;
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(JtJ);
    if (ldlt.info() != Eigen::Success || !ldlt.isPositive())
    {
        message_ += "J^T J is singular: no standard errors";
        return;
    }
    const Eigen::Matrix3d cov =
        (r.squaredNorm()/dof)*ldlt.solve(Eigen::Matrix3d::Identity());
    if (!(cov.diagonal().array() >= 0).all() || !cov.allFinite())
    {
        message_ += "J^T J is ill-conditioned: no standard errors";
        return;
    }

    tauCError_ = std::sqrt(cov(0, 0));
    kError_ = std::sqrt(cov(1, 1));
    thetaError_ = std::sqrt(cov(2, 2));
    hasErrors_ = true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::erosionCurveFit::erosionCurveFit
(
    const scalarList& tau,
    const scalarList& rate,
    const boolList& upperBound,
    const scalar thresholdRate,
    const residualType residual
)
:
    tau_(tau),
    rate_(rate),
    upperBound_(upperBound),
    thresholdRate_(thresholdRate),
    residual_(residual),
    nEroding_(0),
    nBounds_(0),
    nBoundsViolated_(0),
    tauCLower_(0),
    tauCUpper_(-1),
    fitted_(false),
    hasErrors_(false),
    message_(),
    tauC_(0),
    k_(0),
    theta_(0),
    tauCError_(0),
    kError_(0),
    thetaError_(0),
    rmsResidual_(0),
    rmsRateResidual_(0),
    lmStatus_(-2)
{
    checkAndBound();
    fit();
}


Foam::erosionCurveFit::erosionCurveFit
(
    const scalarList& tau,
    const scalarList& rate,
    const scalar thresholdRate,
    const residualType residual
)
:
    erosionCurveFit
    (
        tau, rate, boolList(rate.size(), false), thresholdRate, residual
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::erosionCurveFit::rate
(
    const scalar tau,
    const scalar tauC,
    const scalar k,
    const scalar theta
)
{
    // paper Eq. 2, stresses in units of 1 Pa
    return tau > tauC ? k*std::pow(tau - tauC, theta) : 0;
}


#define checkFitted()                                                         \
    if (!fitted_)                                                             \
    {                                                                         \
        FatalErrorInFunction                                                  \
            << "no fit: " << message_ << exit(FatalError);                    \
    }

#define checkErrors()                                                         \
    checkFitted();                                                            \
    if (!hasErrors_)                                                          \
    {                                                                         \
        FatalErrorInFunction                                                  \
            << "no standard errors: " << message_ << exit(FatalError);        \
    }


Foam::scalar Foam::erosionCurveFit::rate(const scalar tau) const
{
    checkFitted();
    return rate(tau, tauC_, k_, theta_);
}


Foam::scalar Foam::erosionCurveFit::tauC() const
{
    checkFitted();
    return tauC_;
}


Foam::scalar Foam::erosionCurveFit::k() const
{
    checkFitted();
    return k_;
}


Foam::scalar Foam::erosionCurveFit::theta() const
{
    checkFitted();
    return theta_;
}


Foam::scalar Foam::erosionCurveFit::tauCError() const
{
    checkErrors();
    return tauCError_;
}


Foam::scalar Foam::erosionCurveFit::kError() const
{
    checkErrors();
    return kError_;
}


Foam::scalar Foam::erosionCurveFit::thetaError() const
{
    checkErrors();
    return thetaError_;
}


Foam::scalar Foam::erosionCurveFit::rmsResidual() const
{
    checkFitted();
    return rmsResidual_;
}


Foam::scalar Foam::erosionCurveFit::rmsRateResidual() const
{
    checkFitted();
    return rmsRateResidual_;
}


Foam::scalar Foam::erosionCurveFit::thresholdStressFit() const
{
    checkFitted();
    return tauC_ + std::pow(thresholdRate_/k_, 1.0/theta_);
}


Foam::scalar Foam::erosionCurveFit::thresholdStressData
(
    boundType& kind
) const
{
    kind = boundType::none;

    // The measured points only: a rate bound is not a rate to interpolate
    DynamicList<scalar> tauM, rateM;
    forAll(tau_, i)
    {
        if (!upperBound_[i])
        {
            tauM.append(tau_[i]);
            rateM.append(rate_[i]);
        }
    }
    if (tauM.empty())
    {
        return 0;
    }

    SortableList<scalar> sorted(tauM);
    const labelList& order = sorted.indices();

    const scalar firstRate = rateM[order[0]];
    if (firstRate >= thresholdRate_)
    {
        kind = boundType::upperBound;
        return sorted[0];
    }

    for (label j = 1; j < order.size(); ++j)
    {
        const scalar r0 = rateM[order[j-1]];
        const scalar r1 = rateM[order[j]];
        if (r0 < thresholdRate_ && r1 >= thresholdRate_)
        {
            kind = boundType::value;
            const scalar w = (thresholdRate_ - r0)/(r1 - r0);
            return sorted[j-1] + w*(sorted[j] - sorted[j-1]);
        }
    }

    kind = boundType::lowerBound;
    return sorted.last();
}


#undef checkErrors
#undef checkFitted

// ************************************************************************* //
