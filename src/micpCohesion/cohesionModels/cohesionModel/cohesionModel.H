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
    Foam::cohesionModel

Group
    grpMicpCohesion

Description
    Base class of the cohesion models (run-time selectable, entry
    'cohesionModel'): none, sjkr, sjkr2, cementedBond, parallelBond.
    Selected once per cloud; each derived class hands out a non-virtual
    inline 'kernel' (derived from kernelBase) whose normalForce() returns
    the (attractive, <= 0) cohesion part of the normal force along e_n,
    whose separate() is called when a contact opens (d_n <= 0), and whose
    bonded(h) and bondForce() (kernelBase: no bond) give a bond in parallel
    with the contact (parallelBond; contactKernel calls them for every
    model). A bonding model (bonds() true) also cements touching contacts
    once (cement(), demCloud::cement). A model with per-contact state
    beyond the contact history files (parallelBond's bond forces) names its
    restart file (contactStateName()) and writes and reads it
    (writeContactState, readContactState; demCloudBonds.C).

    A new model: one header with registerContactLawModel(cohesion, <name>)
    (a .C only for code that is not inline); see contactLawModelList.H.

Usage
    \verbatim
    cohesionModel   sjkr;   // none | sjkr | sjkr2 | cementedBond | parallelBond
    \endverbatim

SourceFiles
    cohesionModel.C
    cohesionModelNew.C

\*---------------------------------------------------------------------------*/

#ifndef cohesionModel_H
#define cohesionModel_H

#include "dictionary.H"
#include "MinMax.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "contactGeometry.H"
#include "contactHistory.H"
#include "contactPairCoefficients.H"
#include "contactForce.H"
#include "contactLawModelList.H"
#include "genericKernels.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

//- The methods of a cohesion kernel (see cohesionModel::kernelBase), for
//  declareGenericKernels
#define cohesionKernelMethods(method)                                         \
    method                                                                    \
    (                                                                         \
        scalar, normalForce,                                                  \
        (                                                                     \
            const contactPairCoefficients& c,                                 \
            const contactGeometry& g,                                         \
            contactHistory& h                                                 \
        ),                                                                    \
        (c, g, h)                                                             \
    )                                                                         \
    method(void, separate, (contactHistory& h), (h))                          \
    method(bool, bonded, (const contactHistory& h), (h))                      \
    method                                                                    \
    (                                                                         \
        void, bondForce,                                                      \
        (                                                                     \
            const contactPairCoefficients& c,                                 \
            const contactGeometry& g,                                         \
            const scalar deltaT,                                              \
            contactHistory& h,                                                \
            contactForce& f                                                   \
        ),                                                                    \
        (c, g, deltaT, h, f)                                                  \
    )


namespace Foam
{

/*---------------------------------------------------------------------------*                        Class cohesionModel Declaration
\*---------------------------------------------------------------------------*/

class cohesionModel
{
public:

    // Public Classes

        //- Base of the inline kernels: nothing to do on separation, no bond
        //  in parallel with the contact (a kernel hides what it does)
        struct kernelBase
        {
            //- The contact opened: nothing to do (default)
            inline void separate(contactHistory&) const
            {}

            //- Is there an intact bond in parallel with contact h?
            inline bool bonded(const contactHistory&) const
            {
                return false;
            }

            //- Update the bond of h and add its force and torques to f
            inline void bondForce
            (
                const contactPairCoefficients&,
                const contactGeometry&,
                const scalar,
                contactHistory&,
                contactForce&
            ) const
            {}
        };

        //- The generic path (one virtual call per contact): genericKernel,
        //  genericKernelOf<Kernel>, virtualKernel (genericKernels.H)
        declareGenericKernels(cohesionKernelMethods);


    //- Runtime type information
    TypeName("cohesionModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            cohesionModel,
            dictionary,
            (const dictionary& dict),
            (dict)
        );


    // Constructors

        //- Default construct
        cohesionModel() = default;

        //- No copy construct
        cohesionModel(const cohesionModel&) = delete;

        //- No copy assignment
        void operator=(const cohesionModel&) = delete;


    // Selectors

        //- Select from the entry 'cohesionModel' of dict
        static autoPtr<cohesionModel> New(const dictionary& dict);


    //- Destructor
    virtual ~cohesionModel() = default;


    // Member Functions

        //- Does the model cement contacts (cement())?
        virtual bool bonds() const
        {
            return false;
        }

        //- Cement the contact of particles idI and idJ; true if a bond was
        //  made (default: never)
        virtual bool cement
        (
            const contactPairCoefficients&,
            const contactGeometry&,
            const label,
            const label,
            contactHistory&
        ) const
        {
            return false;
        }

        //- Square of the highest angular frequency of the bond of the
        //  contact [1/s^2] (time-step check; default: no bond, 0)
        virtual scalar bondFrequencySqr
        (
            const contactPairCoefficients&,
            const contactGeometry&,
            const scalar invMassI,
            const scalar invMassJ,
            const scalar invInertiaI,
            const scalar invInertiaJ
        ) const
        {
            return 0;
        }


    // Per-contact state beyond the contact history files (restart)

        //- Name of the model's restart file of per-contact state, in
        //  <time>/uniform/<cloud>/ (default: none, word::null)
        virtual word contactStateName() const
        {
            return word::null;
        }

        //- Does contact h carry such state (to be written)?
        virtual bool hasContactState(const contactHistory&) const
        {
            return false;
        }

        //- Write the state of the contacts h (in this order) as entries
        virtual void writeContactState
        (
            const UList<const contactHistory*>& h,
            Ostream& os
        ) const
        {}

        //- Read the entries of writeContactState from dict into the
        //  contacts h (in the order written; nullptr: the contact is gone,
        //  skipped); returns the number of contacts set
        virtual label readContactState
        (
            const dictionary& dict,
            const UList<contactHistory*>& h
        ) const
        {
            return 0;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
