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

\*---------------------------------------------------------------------------*/

#include "erosionSignalAnalysis.H"
#include "error.H"
#include "mathematicalConstants.H"

#include <fftw3.h>

#include <cmath>

// * * * * * * * * * * * * * * * Static Data * * * * * * * * * * * * * * * * //

constexpr Foam::scalar Foam::erosionSignalAnalysis::protrusionDefault;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::erosionSignalAnalysis::check
(
    const List<scalarList>& heights
) const
{
    if (times_.size() < 2)
    {
        FatalErrorInFunction
            << "needs at least 2 samples, not " << times_.size()
            << exit(FatalError);
    }
    if (heights.empty())
    {
        FatalErrorInFunction
            << "no channel" << exit(FatalError);
    }
    if (names_.size() != heights.size())
    {
        FatalErrorInFunction
            << names_.size() << " channel names for " << heights.size()
            << " channels" << exit(FatalError);
    }
    forAll(heights, i)
    {
        if (heights[i].size() != times_.size())
        {
            FatalErrorInFunction
                << "channel " << names_[i] << " has " << heights[i].size()
                << " samples for " << times_.size() << " times"
                << exit(FatalError);
        }
    }
    if (cutoffFrequency_ < 0 || !(protrusion_ > 0))
    {
        FatalErrorInFunction
            << "needs cutoff frequency >= 0 and protrusion > 0, not "
            << cutoffFrequency_ << " Hz and " << protrusion_ << " m"
            << exit(FatalError);
    }

    const label n = times_.size();
    const scalar dt = (times_[n-1] - times_[0])/(n - 1);
    if (!(dt > 0))
    {
        FatalErrorInFunction
            << "times must increase" << exit(FatalError);
    }
    for (label j = 1; j < n; ++j)
    {
        if (mag(times_[j] - times_[j-1] - dt) > 1e-6*dt)
        {
            FatalErrorInFunction
                << "samples must be evenly spaced: step " << j << " is "
                << times_[j] - times_[j-1] << " s, the mean " << dt << " s"
                << exit(FatalError);
        }
    }
}


Foam::scalarList Foam::erosionSignalAnalysis::lowPass
(
    const scalarList& h
) const
{
    if (cutoffFrequency_ == 0)
    {
        return h;
    }

    const label n = h.size();
    const label m = 2*n;
    const scalar dt = (times_[n-1] - times_[0])/(n - 1);

    double* in = static_cast<double*>(fftw_malloc(sizeof(double)*m));
    fftw_complex* out =
        static_cast<fftw_complex*>
        (
            fftw_malloc(sizeof(fftw_complex)*(m/2 + 1))
        );

    // Even (mirrored) extension: no jump at the wrap-round
    for (label j = 0; j < n; ++j)
    {
        in[j] = h[j];
        in[m - 1 - j] = h[j];
    }

    const fftw_plan forward =
        fftw_plan_dft_r2c_1d(m, in, out, FFTW_ESTIMATE);
    const fftw_plan backward =
        fftw_plan_dft_c2r_1d(m, out, in, FFTW_ESTIMATE);

    fftw_execute(forward);

    // Gaussian transfer function, -3 dB at the cutoff; FFTW's transforms
    // are unnormalised: divide by m
    const scalar a = 0.5*std::log(2.0)/sqr(cutoffFrequency_);
    for (label k = 0; k <= m/2; ++k)
    {
        const scalar f = k/(m*dt);
        const scalar H = std::exp(-a*f*f)/m;
        out[k][0] *= H;
        out[k][1] *= H;
    }

    fftw_execute(backward);

    scalarList result(n);
    for (label j = 0; j < n; ++j)
    {
        result[j] = in[j];
    }

    fftw_destroy_plan(forward);
    fftw_destroy_plan(backward);
    fftw_free(in);
    fftw_free(out);

    return result;
}


void Foam::erosionSignalAnalysis::pick(const label i)
{
    const scalarList& h = filtered_[i];
    const scalar h0 = h[0];

    eroded_[i] = false;
    erosionTime_[i] = erosionTimeLowerBound();

    for (label j = 1; j < h.size(); ++j)
    {
        const scalar d0 = h0 - h[j-1];
        const scalar d1 = h0 - h[j];
        if (d1 >= protrusion_)
        {
            // d0 < protrusion: the first crossing, interpolated
            const scalar w = (protrusion_ - d0)/(d1 - d0);
            const scalar t = times_[j-1] + w*(times_[j] - times_[j-1]);
            eroded_[i] = true;
            erosionTime_[i] = t - times_[0];
            return;
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::erosionSignalAnalysis::erosionSignalAnalysis
(
    const scalarList& times,
    const List<scalarList>& heights,
    const scalar cutoffFrequency,
    const scalar protrusion,
    const wordList& names
)
:
    times_(times),
    names_(names),
    cutoffFrequency_(cutoffFrequency),
    protrusion_(protrusion),
    filtered_(heights.size()),
    eroded_(heights.size(), false),
    erosionTime_(heights.size(), Zero)
{
    if (names_.empty())
    {
        names_.setSize(heights.size());
        forAll(names_, i)
        {
            names_[i] = "Ch" + Foam::name(i + 1);
        }
    }

    check(heights);

    forAll(heights, i)
    {
        filtered_[i] = lowPass(heights[i]);
        pick(i);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::erosionSignalAnalysis::filterSigma
(
    const scalar cutoffFrequency
)
{
    // H(f) = exp(-f^2/(2 sigma_f^2)) with sigma_f = f_c/sqrt(ln 2) is the
    // transform of a Gaussian of sigma_t = 1/(2 pi sigma_f)
    return
        std::sqrt(std::log(2.0))
       /(constant::mathematical::twoPi*cutoffFrequency);
}


Foam::scalar Foam::erosionSignalAnalysis::erosionTime(const label i) const
{
    if (!eroded_[i])
    {
        FatalErrorInFunction
            << "channel " << names_[i] << " did not erode (erosion time > "
            << erosionTimeLowerBound() << " s)" << exit(FatalError);
    }
    return erosionTime_[i];
}


Foam::scalar Foam::erosionSignalAnalysis::erosionTimeLowerBound() const
{
    return times_.last() - times_.first();
}


Foam::label Foam::erosionSignalAnalysis::nEroded() const
{
    label n = 0;
    for (const bool e : eroded_)
    {
        n += e;
    }
    return n;
}


Foam::scalar Foam::erosionSignalAnalysis::meanErosionTime() const
{
    if (nEroded() == 0)
    {
        FatalErrorInFunction
            << "no channel eroded in " << erosionTimeLowerBound() << " s"
            << exit(FatalError);
    }
    scalar sum = 0;
    forAll(eroded_, i)
    {
        if (eroded_[i])
        {
            sum += erosionTime_[i];
        }
    }
    return sum/nEroded();
}


Foam::scalar Foam::erosionSignalAnalysis::erosionRate() const
{
    // m/s -> mm/h: 1000 mm/m, 3600 s/h
    return protrusion_/meanErosionTime()*1000*3600;
}


Foam::scalar Foam::erosionSignalAnalysis::erosionRateUpperBound() const
{
    return protrusion_/erosionTimeLowerBound()*1000*3600;
}


// ************************************************************************* //
