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

#include "grainRemoval.H"
#include "dictionary.H"
#include "Time.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::grainRemoval::grainRemoval(const dictionary& cloudDict)
:
    bounds_(false),
    box_(),
    downstream_(false),
    origin_(Zero),
    direction_(1, 0, 0),
    distance_(VGREAT),
    nRemoved_(0),
    removedMass_(0),
    filePtr_()
{
    if (cloudDict.found("removal"))
    {
        const dictionary& rd = cloudDict.subDict("removal");
        if (rd.found("bounds"))
        {
            bounds_ = true;
            box_ = rd.get<boundBox>("bounds");
        }
        if (rd.found("distance"))
        {
            downstream_ = true;
            origin_ = rd.get<vector>("origin");
            direction_ = rd.get<vector>("direction");
            direction_ /= mag(direction_);
            distance_ = rd.get<scalar>("distance");
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::grainRemoval::select
(
    const UList<vector>& x,
    const UList<scalar>& mass,
    boolList& keep,
    scalar& removedMass
) const
{
    keep.setSize(x.size());
    keep = true;
    label count = 0;
    removedMass = 0;
    forAll(x, i)
    {
        if (outside(x[i]))
        {
            keep[i] = false;
            ++count;
            removedMass += mass[i];
        }
    }
    return count;
}


void Foam::grainRemoval::record
(
    const Time& runTime,
    const word& cloudName,
    const scalar t,
    const label count,
    const scalar m,
    const label nInCloud
)
{
    nRemoved_ += count;
    removedMass_ += m;

    Info<< "demCloud " << cloudName << ": removed " << count << " grains ("
        << m << " kg) at t = " << t << " s; total removed "
        << nRemoved_ << ", in cloud " << nInCloud << endl;

    if (Pstream::master())
    {
        if (!filePtr_.valid())
        {
            const fileName dir
            (
                runTime.globalPath()/"postProcessing"/(cloudName + "Removal")
               /runTime.timeName()
            );
            mkDir(dir);
            filePtr_.reset(new OFstream(dir/"removed.dat"));
            filePtr_()
                << "# Grains removed from demCloud " << cloudName << nl
                << "# time [s]\tcount\tmass [kg]\ttotal count\t"
                << "total mass [kg]\tin cloud" << nl;
        }
        OFstream& os = filePtr_();
        os.precision(12);
        os  << t << tab << count << tab << m << tab << nRemoved_
            << tab << removedMass_ << tab << nInCloud << endl;
    }
}


// ************************************************************************* //
