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
    Foam::erosionSummary

Group
    grpErosionFunctionObjects

Description
    The end-of-run reading of the erosion monitor's surface-height series
    (paper Sec. 3.1), through erosionSignalAnalysis:

    1. the samples at or after the start of erosion t_0 (the release of the
       grains) are kept and resampled by linear interpolation onto as many
       evenly spaced times over the same interval (the analysis needs even
       spacing; a run with a fixed time step is unchanged by this);
    2. the reference of the drop per channel, h_0,i: given (the monitor's
       initialHeight), or referenceHeight(), the mean of the unfiltered
       heights of the samples at or before t_0, over the last
       referenceTime before it (default: all of them), i.e. the surface
       before the release, where no grain moves (frozen); a series with
       no sample before t_0 has its first sample. Not the filtered height
       at t_0: the centred filter mixes the samples after the release into
       it, and the grains lifted over the windows right after the release
       raise it (CC4 at 0.47 m/s: 1.3 -> 2.3 mm for 20-40 ms), so that a
       surface that never went 1 mm below its start was read as eroded
       (issue 16; tutorials/efa/PROTOCOL.md Sec. 5). The monitor's
       stopWhenEroded measures from the same referenceHeight();
    per channel i the crossing is picked where the low-pass filtered
       height has dropped to h_0,i - h_p: the analysis measures the drop
       from its filtered first sample H_i, so it is run with the
       protrusion h_p - (h_0,i - H_i) per channel. A channel whose height
       is already h_p below h_0,i at t_0 eroded at t_0;
    3. erosion time per channel from t_0 (erosionStart), "no erosion"
       with the lower bound (from t_0 to the last sample) otherwise, and
       \f[
           \dot z = \frac{h_p}{\overline{t_e}} \quad [mm/h]
       \f]
       over the channels that eroded; with none, the rate is not measured:
       only the upper bound h_p/duration is given (erosionRateKind
       upperBound), never a rate of 0;
    4. the descent rate over all channels, resolved below h_p as well:
       \f[
           \dot z_d = \frac{1}{N} \sum_i
           \begin{cases}
               h_p/t_{e,i} & \text{channel i eroded} \\
               \max(h_{0,i} - h_i(t_{end}), 0)/(t_{end} - t_0) & \text{otherwise}
           \end{cases}
           \quad [mm/h]
       \f]
       (deposition counts as no descent).
    5. the descent rate over the whole run, all channels alike, eroded or
       not (the run-length criterion's second measure, issue 16: it does
       not depend on the 1 mm crossing, and a run capped before every
       channel eroded still gives it):
       \f[
           \dot z_{run} = \frac{1}{N} \sum_i
           \frac{\max(h_{0,i} - h_i(t_{end}), 0)}{t_{end} - t_0}
           \quad [mm/h]
       \f]
       (a window emptied of grains reads the region's bottom, so its drop
       is then the depth of the region, not of the erosion).

    Fewer than 2 samples after t_0: no analysis (valid() is false).

SourceFiles
    erosionSummary.C

\*---------------------------------------------------------------------------*/

#ifndef erosionSummary_H
#define erosionSummary_H

#include "scalarList.H"
#include "wordList.H"
#include "boolList.H"
#include "word.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class Ostream;

/*---------------------------------------------------------------------------*\
                        Class erosionSummary Declaration
\*---------------------------------------------------------------------------*/

class erosionSummary
{
    // Private Data

        //- Channel names
        wordList names_;

        //- Protrusion thickness [m]
        scalar protrusion_;

        //- Start of erosion: the origin of the erosion times [s]
        scalar erosionStart_;

        //- First and last sample analysed [s]
        scalar startTime_;
        scalar endTime_;

        //- Number of samples analysed
        label nSamples_;

        //- Per channel: eroded, and erosion time from startTime_ [s]
        boolList eroded_;
        scalarList erosionTime_;

        //- Per channel: the reference of the drop h_0,i [m]
        scalarList referenceHeights_;

        //- Number of samples averaged into each reference (0: given)
        label nReferenceSamples_;

        //- Per channel: drop from the reference to the last sample [m]
        scalarList drop_;


public:

    // Constructors

        //- Construct from the sample times [s] (increasing, those before
        //  the start of erosion included), per-channel heights [m], the
        //  references of the drop [m] (or empty: referenceHeight() of each
        //  channel), the start of erosion [s], the cutoff frequency [Hz],
        //  the protrusion [m], the names and the span of the reference
        //  before the start of erosion [s]
        erosionSummary
        (
            const UList<scalar>& times,
            const UList<scalarList>& heights,
            const UList<scalar>& initialHeights,
            const scalar erosionStart,
            const scalar cutoffFrequency,
            const scalar protrusion,
            const wordList& names,
            const scalar referenceTime
        );

        //- Construct as above with the reference over all the samples
        //  before the start of erosion
        erosionSummary
        (
            const UList<scalar>& times,
            const UList<scalarList>& heights,
            const UList<scalar>& initialHeights,
            const scalar erosionStart,
            const scalar cutoffFrequency,
            const scalar protrusion,
            const wordList& names
        );


    // Member Functions

        //- The reference of the drop of one channel [m], the one definition
        //  of "the surface before erosion" for the summary and for
        //  stopWhenEroded: the mean of the unfiltered heights h of the
        //  samples at times t with erosionStart - referenceTime <= t <=
        //  erosionStart (the surface before the release); no such sample:
        //  the first sample. nSamples: how many were averaged. Needs at
        //  least one sample
        static scalar referenceHeight
        (
            const UList<scalar>& t,
            const UList<scalar>& h,
            const scalar erosionStart,
            const scalar referenceTime,
            label& nSamples
        );

        //- Resample (t, y) by linear interpolation onto the times tNew
        static scalarList resample
        (
            const UList<scalar>& t,
            const UList<scalar>& y,
            const UList<scalar>& tNew
        );

        //- Were there enough samples (2) to analyse?
        bool valid() const
        {
            return nSamples_ >= 2;
        }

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

        //- The reference of the drop of channel i [m]
        scalar referenceHeight(const label i) const
        {
            return referenceHeights_[i];
        }

        //- Number of samples averaged into each reference (0: given)
        label nReferenceSamples() const
        {
            return nReferenceSamples_;
        }

        //- Protrusion thickness h_p [m]
        scalar protrusion() const
        {
            return protrusion_;
        }

        //- Number of samples analysed
        label nSamples() const
        {
            return nSamples_;
        }

        //- Duration from the start of erosion to the last sample [s]: the
        //  lower bound of the erosion time of a channel that did not erode
        scalar duration() const
        {
            return endTime_ - erosionStart_;
        }

        //- Did channel i erode?
        bool eroded(const label i) const
        {
            return eroded_[i];
        }

        //- Erosion time of channel i from the start of erosion [s]
        //  (the lower bound duration() if it did not erode)
        scalar erosionTime(const label i) const
        {
            return erosionTime_[i];
        }

        //- Number of channels that eroded
        label nEroded() const;

        //- Mean erosion time of the channels that eroded [s] (0 if none)
        scalar meanErosionTime() const;

        //- Is the rate resolved: a channel eroded after the first sample?
        bool rateResolved() const;

        //- Erosion rate h_p/mean erosion time [mm/h] (fails if not
        //  rateResolved())
        scalar erosionRate() const;

        //- Lower bound of the rate when every eroded channel had eroded by
        //  the first sample: h_p/sample spacing [mm/h]
        scalar erosionRateLowerBound() const;

        //- Upper bound of the rate with no channel eroded: h_p/duration
        //  [mm/h]
        scalar erosionRateUpperBound() const;

        //- Descent rate over all channels [mm/h]: h_p/t_e where a channel
        //  eroded, its drop over the duration where it did not (0 if not
        //  valid)
        scalar descentRate() const;

        //- Descent rate over the whole run [mm/h]: the mean drop of all
        //  channels from their reference height to the last sample over
        //  the duration (0 if not valid)
        scalar runDescentRate() const;

        //- Write as keyword-value lines
        void write(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
