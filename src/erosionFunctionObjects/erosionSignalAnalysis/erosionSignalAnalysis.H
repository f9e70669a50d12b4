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

Class
    Foam::erosionSignalAnalysis

Group
    grpErosionFunctionObjects

Description
    The EFA reading of surface-height signals (paper Sec. 3.1): per channel
    (default three, Ch1-Ch3: the front, middle and back of the specimen, as
    the paper's ultrasonic channels) the erosion time, the time at which
    the low-pass filtered surface has dropped by the protrusion thickness
    (1 mm) below its initial height; and the erosion rate
    \f[
        \dot z = \frac{h_p}{\overline{t_e}}
    \f]
    with the mean taken over the channels that eroded (the paper excludes
    the others), in mm/h.

    Filter: FFTW real-to-complex transform of the signal extended evenly
    (mirrored) to twice its length, so that it has no jump where the
    transform wraps round, multiplied by the Gaussian transfer function
    \f[
        H(f) = \exp\left(-\frac{\ln 2}{2} \left(\frac{f}{f_c}\right)^2\right)
    \f]
    (amplitude 1/sqrt(2), -3 dB, at the cutoff f_c), and transformed back.
    A Gaussian filter has no overshoot: a step stays monotone, so noise is
    removed without creating spurious crossings (an ideal, rectangular
    cutoff would ring). In time it is the convolution with a Gaussian of
    standard deviation sigma_t = sqrt(ln 2)/(2 pi f_c). Cutoff 0: no
    filtering.

    Initial height: the filtered signal at the first sample. Crossing:
    linear interpolation between the first pair of samples at which the
    drop (initial height minus filtered height) reaches h_p. A channel
    whose surface never drops by h_p (also one raised by deposition, paper
    Fig. 3c) has "no erosion": its erosion time exceeds the duration of
    the signal, a lower bound. With no channel eroded the rate is only
    bounded: below h_p/duration.

    \vartable
        h_p        | protrusion thickness, 1 mm (EFA, Briaud et al. 2001) [m]
        t_e        | erosion time of a channel [s]
        f_c        | cutoff frequency [Hz]
    \endvartable

    The samples must be evenly spaced in time (to 1e-6 relative).

SourceFiles
    erosionSignalAnalysis.C

\*---------------------------------------------------------------------------*/

#ifndef erosionSignalAnalysis_H
#define erosionSignalAnalysis_H

#include "scalarList.H"
#include "wordList.H"
#include "boolList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class erosionSignalAnalysis Declaration
\*---------------------------------------------------------------------------*/

class erosionSignalAnalysis
{
    // Private Data

        //- Sample times [s]
        scalarList times_;

        //- Channel names
        wordList names_;

        //- Cutoff frequency [Hz] (0: none)
        scalar cutoffFrequency_;

        //- Protrusion thickness [m]
        scalar protrusion_;

        //- Filtered heights [m] per channel
        List<scalarList> filtered_;

        //- Per channel: eroded, and erosion time [s] (or its lower bound)
        boolList eroded_;
        scalarList erosionTime_;


    // Private Member Functions

        //- Check sizes and spacing
        void check(const List<scalarList>& heights) const;

        //- Gaussian low-pass filter of one signal with FFTW
        scalarList lowPass(const scalarList& h) const;

        //- Pick the erosion time of channel i
        void pick(const label i);


public:

    // Static Data

        //- Default protrusion thickness [m] (EFA: 1 mm, paper Sec. 2.3)
        static constexpr scalar protrusionDefault = 1e-3;


    // Constructors

        //- Construct from sample times [s] and per-channel heights [m];
        //  names default to Ch1, Ch2, ...
        erosionSignalAnalysis
        (
            const scalarList& times,
            const List<scalarList>& heights,
            const scalar cutoffFrequency,
            const scalar protrusion = protrusionDefault,
            const wordList& names = wordList()
        );


    // Member Functions

        //- Standard deviation in time of the Gaussian filter [s]
        static scalar filterSigma(const scalar cutoffFrequency);

        //- Number of channels
        label nChannels() const
        {
            return names_.size();
        }

        //- Channel names
        const wordList& names() const
        {
            return names_;
        }

        //- Filtered heights of channel i [m]
        const scalarList& filtered(const label i) const
        {
            return filtered_[i];
        }

        //- Whether channel i eroded (dropped by the protrusion)
        bool eroded(const label i) const
        {
            return eroded_[i];
        }

        //- Erosion time of channel i [s], from the first sample
        //  (fails if the channel did not erode)
        scalar erosionTime(const label i) const;

        //- Lower bound of the erosion time of a channel that did not
        //  erode: the duration of the signal [s]
        scalar erosionTimeLowerBound() const;

        //- Number of channels that eroded
        label nEroded() const;

        //- Mean erosion time of the channels that eroded [s] (fails if none)
        scalar meanErosionTime() const;

        //- Erosion rate h_p/mean erosion time [mm/h] (fails if none eroded)
        scalar erosionRate() const;

        //- Upper bound of the erosion rate when no channel eroded:
        //  h_p/duration [mm/h]
        scalar erosionRateUpperBound() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
