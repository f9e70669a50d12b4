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

#include "erosionSummary.H"
#include "erosionSignalAnalysis.H"
#include "DynamicList.H"
#include "Ostream.H"
#include "error.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::erosionSummary::erosionSummary
(
    const UList<scalar>& times,
    const UList<scalarList>& heights,
    const UList<scalar>& initialHeights,
    const scalar erosionStart,
    const scalar cutoffFrequency,
    const scalar protrusion,
    const wordList& names,
    const scalar referenceTime
)
:
    names_(names),
    protrusion_(protrusion),
    erosionStart_(erosionStart),
    startTime_(0),
    endTime_(0),
    nSamples_(0),
    eroded_(names.size(), false),
    erosionTime_(names.size(), Zero),
    referenceHeights_(names.size(), Zero),
    nReferenceSamples_(0),
    drop_(names.size(), Zero)
{
    if
    (
        heights.size() != names_.size()
     || (initialHeights.size() && initialHeights.size() != names_.size())
     || !(protrusion_ > 0)
     || !(referenceTime >= 0)
    )
    {
        FatalErrorInFunction
            << names_.size() << " channels, " << heights.size()
            << " height series and " << initialHeights.size()
            << " initial heights, protrusion " << protrusion_
            << ", reference time " << referenceTime << exit(FatalError);
    }

    // The samples at or after the start of erosion
    DynamicList<label> kept;
    forAll(times, j)
    {
        if (times[j] >= erosionStart - 1e-12*max(mag(erosionStart), 1))
        {
            if (kept.size() && !(times[j] > times[kept.last()]))
            {
                FatalErrorInFunction
                    << "sample times must increase: " << times[kept.last()]
                    << " then " << times[j] << exit(FatalError);
            }
            kept.append(j);
        }
    }
    nSamples_ = kept.size();
    if (nSamples_ < 2)
    {
        return;
    }

    scalarList t(nSamples_);
    forAll(kept, j)
    {
        t[j] = times[kept[j]];
    }
    startTime_ = t.first();
    endTime_ = t.last();

    // Evenly spaced times over the same interval
    scalarList te(nSamples_);
    forAll(te, j)
    {
        te[j] = startTime_ + (endTime_ - startTime_)*j/(nSamples_ - 1);
    }
    te.last() = endTime_;

    List<scalarList> h(names_.size());
    forAll(h, i)
    {
        if (heights[i].size() != times.size())
        {
            FatalErrorInFunction
                << "channel " << names_[i] << " has " << heights[i].size()
                << " samples for " << times.size() << " times"
                << exit(FatalError);
        }
        scalarList y(nSamples_);
        forAll(kept, j)
        {
            y[j] = heights[i][kept[j]];
        }
        h[i] = resample(t, y, te);
    }

    // The references of the drop: given, or the surface before the release
    if (initialHeights.size())
    {
        referenceHeights_ = initialHeights;
    }
    else
    {
        forAll(heights, i)
        {
            referenceHeights_[i] =
                referenceHeight
                (
                    times, heights[i], erosionStart, referenceTime,
                    nReferenceSamples_
                );
        }
    }

    // First pass: the filtered first samples H_i
    const erosionSignalAnalysis first
    (
        te, h, cutoffFrequency, protrusion_, names_
    );

    forAll(h, i)
    {
        // The reference relative to the filtered first sample
        const scalar offset = referenceHeights_[i] - first.filtered(i).first();
        const scalar hpi = protrusion_ - offset;

        // the drop from the reference to the last sample
        drop_[i] = referenceHeights_[i] - h[i].last();

        if (mag(offset) <= 1e-12*protrusion_)
        {
            eroded_[i] = first.eroded(i);
            erosionTime_[i] = eroded_[i] ? first.erosionTime(i) : 0;
        }
        else if (!(hpi > 0))
        {
            // Already h_p below the initial height at the start
            eroded_[i] = true;
            erosionTime_[i] = 0;
        }
        else
        {
            const erosionSignalAnalysis one
            (
                te,
                List<scalarList>(1, h[i]),
                cutoffFrequency,
                hpi,
                wordList(1, names_[i])
            );
            eroded_[i] = one.eroded(0);
            erosionTime_[i] = eroded_[i] ? one.erosionTime(0) : 0;
        }

        // From the start of erosion (the analysis counts from the first
        // sample kept, at or after it); no erosion: the lower bound
        erosionTime_[i] =
            eroded_[i]
          ? erosionTime_[i] + startTime_ - erosionStart_
          : duration();
    }
}


Foam::erosionSummary::erosionSummary
(
    const UList<scalar>& times,
    const UList<scalarList>& heights,
    const UList<scalar>& initialHeights,
    const scalar erosionStart,
    const scalar cutoffFrequency,
    const scalar protrusion,
    const wordList& names
)
:
    erosionSummary
    (
        times, heights, initialHeights, erosionStart, cutoffFrequency,
        protrusion, names, GREAT
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::erosionSummary::referenceHeight
(
    const UList<scalar>& t,
    const UList<scalar>& h,
    const scalar erosionStart,
    const scalar referenceTime,
    label& nSamples
)
{
    if (t.empty() || h.size() != t.size())
    {
        FatalErrorInFunction
            << t.size() << " sample times and " << h.size() << " heights:"
            << " no reference height" << exit(FatalError);
    }

    // The samples at or before the start of erosion, over referenceTime
    // (the same round-off tolerance as the analysed samples' selection)
    const scalar eps = 1e-12*max(mag(erosionStart), 1);
    const scalar from =
        referenceTime < GREAT ? erosionStart - referenceTime : -GREAT;
    nSamples = 0;
    scalar sum = 0;
    forAll(t, j)
    {
        if (t[j] <= erosionStart + eps && t[j] >= from - eps)
        {
            sum += h[j];
            ++nSamples;
        }
    }
    if (nSamples == 0)
    {
        // Nothing before the release (a run that starts at it): its first
        // sample
        nSamples = 1;
        return h[0];
    }
    return sum/nSamples;
}



Foam::scalarList Foam::erosionSummary::resample
(
    const UList<scalar>& t,
    const UList<scalar>& y,
    const UList<scalar>& tNew
)
{
    scalarList result(tNew.size());
    label j = 0;
    forAll(tNew, k)
    {
        const scalar tk = tNew[k];
        while (j < t.size() - 2 && t[j + 1] < tk)
        {
            ++j;
        }
        if (t.size() == 1)
        {
            result[k] = y[0];
            continue;
        }
        const scalar w =
            max(scalar(0), min(scalar(1), (tk - t[j])/(t[j + 1] - t[j])));
        result[k] = (1 - w)*y[j] + w*y[j + 1];
    }
    return result;
}


Foam::label Foam::erosionSummary::nEroded() const
{
    label n = 0;
    for (const bool e : eroded_)
    {
        n += e;
    }
    return n;
}


Foam::scalar Foam::erosionSummary::meanErosionTime() const
{
    const label n = nEroded();
    if (n == 0)
    {
        return 0;
    }
    scalar sum = 0;
    forAll(eroded_, i)
    {
        if (eroded_[i])
        {
            sum += erosionTime_[i];
        }
    }
    return sum/n;
}


bool Foam::erosionSummary::rateResolved() const
{
    return nEroded() > 0 && meanErosionTime() > 0;
}


Foam::scalar Foam::erosionSummary::erosionRate() const
{
    if (!rateResolved())
    {
        FatalErrorInFunction
            << "no erosion rate: " << nEroded() << " channels eroded, mean"
            << " erosion time " << meanErosionTime() << " s"
            << exit(FatalError);
    }
    // m/s -> mm/h: 1000 mm/m, 3600 s/h
    return protrusion_/meanErosionTime()*1000*3600;
}


Foam::scalar Foam::erosionSummary::erosionRateLowerBound() const
{
    return
        nSamples_ >= 2
      ? protrusion_*(nSamples_ - 1)/(endTime_ - startTime_)*1000*3600
      : 0;
}


Foam::scalar Foam::erosionSummary::erosionRateUpperBound() const
{
    return duration() > 0 ? protrusion_/duration()*1000*3600 : 0;
}


Foam::scalar Foam::erosionSummary::descentRate() const
{
    if (!valid() || !(duration() > 0))
    {
        return 0;
    }
    scalar sum = 0;
    forAll(names_, i)
    {
        sum +=
            eroded_[i]
          ? protrusion_/max(erosionTime_[i], SMALL)
          : max(drop_[i], scalar(0))/duration();
    }
    return sum/names_.size()*1000*3600;
}


Foam::scalar Foam::erosionSummary::runDescentRate() const
{
    if (!valid() || !(duration() > 0))
    {
        return 0;
    }
    scalar sum = 0;
    forAll(names_, i)
    {
        sum += max(drop_[i], scalar(0));
    }
    return sum/names_.size()/duration()*1000*3600;
}


void Foam::erosionSummary::write(Ostream& os) const
{
    os.writeEntry("samples", nSamples_);
    if (!valid())
    {
        os.writeEntry("analysed", word("no"));
        return;
    }
    os.writeEntry("erosionStart", erosionStart_);
    os.writeEntry("firstSample", startTime_);
    os.writeEntry("duration", duration());
    os.writeEntry("protrusion", protrusion_);
    // The reference of the 1 mm drop per channel (given, or the mean of the
    // unfiltered surface before the release over nReferenceSamples)
    forAll(names_, i)
    {
        os.writeEntry(word("referenceHeight" + names_[i]), referenceHeights_[i]);
    }
    os.writeEntry("referenceSamples", nReferenceSamples_);
    forAll(names_, i)
    {
        if (eroded_[i])
        {
            os.writeEntry(word("erosionTime" + names_[i]), erosionTime_[i]);
        }
        else
        {
            os.writeEntry(word("erosionTime" + names_[i]), word("none"));
            os.writeEntry(word("erosionTimeLowerBound" + names_[i]), duration());
        }
    }
    os.writeEntry("nEroded", nEroded());
    if (rateResolved())
    {
        os.writeEntry("meanErosionTime", meanErosionTime());
        os.writeEntry("erosionRate", erosionRate());
        os.writeEntry("erosionRateKind", word("value"));
    }
    else if (nEroded())
    {
        // Eroded by the first sample: faster than h_p per sample spacing
        os.writeEntry("meanErosionTime", meanErosionTime());
        os.writeEntry("erosionRate", word("unresolved"));
        os.writeEntry("erosionRateKind", word("lowerBound"));
        os.writeEntry("erosionRateLowerBound", erosionRateLowerBound());
    }
    else
    {
        // No channel dropped h_p before the run ended: not measured, only
        // bounded (zdot < h_p/duration), never a zero rate
        os.writeEntry("erosionRate", word("unresolved"));
        os.writeEntry("erosionRateKind", word("upperBound"));
        os.writeEntry("erosionRateUpperBound", erosionRateUpperBound());
    }
    os.writeEntry("descentRate", descentRate());
    os.writeEntry("runDescentRate", runDescentRate());
}


// ************************************************************************* //
